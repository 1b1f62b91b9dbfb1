#!/bin/sh
# hangs (tests/runner/selftest.sh gives it 2 s)
echo "started"
sleep 600
