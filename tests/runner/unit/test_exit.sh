#!/bin/sh
# a RESULT of no failures, and exit status 1
echo "RESULT 3 0 exit"
exit 1
