#!/bin/sh
# a helper prints FAIL outside CHECK: 3 FAIL lines, 1 of them counted
echo "FAIL stray.c:10: counted"
echo "FAIL train el18: not counted"
echo "FAIL train db_642: not counted"
echo "RESULT 5 1 stray"
exit 1
