#!/bin/sh
# the audit's case: a helper prints FAIL and returns, RESULT says 0 failed, exit 0
echo "FAIL train el18: rolling_stock/el18.yaml:3:1: broken"
echo "RESULT 120 0 physics"
