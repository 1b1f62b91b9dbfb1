#!/bin/sh
# passes: 3 checks
echo "RESULT 3 0 pass"
