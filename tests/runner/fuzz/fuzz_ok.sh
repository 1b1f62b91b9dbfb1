#!/bin/sh
# a libFuzzer target that finds nothing (its closing statistics only)
echo "#1000	DONE   cov: 5 ft: 5 corp: 1/1b"
echo "stat::number_of_executed_units: 1000"
echo "stat::average_exec_per_sec:     1000"
