#!/bin/sh
# exits 0 without a word
exit 0
