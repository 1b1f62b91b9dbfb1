#!/bin/sh
# crashes after its RESULT (in its clean-up)
ulimit -c 0 2>/dev/null
echo "RESULT 4 0 segv"
kill -SEGV $$
