#!/bin/sh
# RESULT counts more failures than it printed FAIL lines
echo "RESULT 2 4 quiet"
exit 1
