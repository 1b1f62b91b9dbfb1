#!/bin/sh
# a libFuzzer target that finds a crash (its sanitizer report, exit status 1)
echo "==1==ERROR: AddressSanitizer: heap-buffer-overflow"
echo "SUMMARY: AddressSanitizer: heap-buffer-overflow"
echo "stat::number_of_executed_units: 10"
exit 1
