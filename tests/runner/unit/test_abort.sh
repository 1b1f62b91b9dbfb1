#!/bin/sh
# aborts (a sanitizer report) before its RESULT
ulimit -c 0 2>/dev/null
echo "a sanitizer report"
kill -ABRT $$
