# fuzz.mk - robustness targets, included by the top Makefile.
#   make fuzz         libFuzzer targets (tests/fuzz/fuzz_*.c: every reader, and
#                     fuzz_run, routes that load run by the simulator) under ASan
#                     and UBSan, in build/fuzz/: each its share of 10^7
#                     executions in all (tests/fuzz/run.sh), at most
#                     FUZZ_SECONDS (900) each; about 12 minutes here (README)
#   make fuzz-smoke   the same, FUZZ_SMOKE_SECONDS (3) per target
#   make fuzz-build   only build them
#   make sweep        the randomized invariants of tests/unit/test_random.c
#                     over SWEEP_CASES (3000) cases instead of make test's few
#                     hundred, and the 10^6-section route
# The library is rebuilt with clang's coverage instrumentation
# (-fsanitize=fuzzer-no-link) into build/fuzz/obj/; new corpus entries go to
# build/fuzz/corpus/TARGET/, crashes to build/fuzz/artifacts/.  The seeds
# in tests/fuzz/corpus/TARGET/ are read, never written.
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 900
FUZZ_SMOKE_SECONDS ?= 3
FUZZ_BUILD   := build/fuzz
FUZZ_SAN     := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_CFLAGS  := -std=c11 -D_POSIX_C_SOURCE=200809L -pthread $(WARN) -O1 -g $(FUZZ_SAN)
FUZZ_LIB_OBJ := $(LIB_SRC:src/%.c=$(FUZZ_BUILD)/obj/%.o)
FUZZ_SRC     := $(wildcard tests/fuzz/fuzz_*.c)
FUZZ_BIN     := $(FUZZ_SRC:tests/fuzz/%.c=$(FUZZ_BUILD)/%)
SWEEP_CASES  ?= 3000

.PHONY: fuzz fuzz-smoke fuzz-build fuzz-targets sweep

$(FUZZ_BUILD)/obj/%.o: src/%.c | $(FUZZ_BUILD)/obj
	$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link -MMD -MP -Iinclude -Isrc \
	  $(SUNDIALS_CFLAGS) $(PKG_CFLAGS) -c $< -o $@

$(FUZZ_BUILD)/libtrainsim.a: $(FUZZ_LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

$(FUZZ_BUILD)/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz.h $(FUZZ_BUILD)/libtrainsim.a
	$(FUZZ_CC) $(FUZZ_CFLAGS) -Wno-missing-prototypes -fsanitize=fuzzer \
	  -DFUZZ_TOP='"$(CURDIR)"' -Iinclude -Isrc $(PKG_CFLAGS) $< \
	  $(FUZZ_BUILD)/libtrainsim.a $(LIBS) -o $@

$(FUZZ_BUILD)/obj:
	mkdir -p $@

# without clang's libFuzzer (Debian: clang, libclang-rt-14-dev) nothing is
# built, and tests/run.sh finds no targets to run
fuzz-build:
	@if echo 'int LLVMFuzzerTestOneInput(const char *d, long n) { return d && n; }' | \
	  $(FUZZ_CC) -fsanitize=fuzzer -x c - -o /dev/null 2>/dev/null; then \
	  $(MAKE) --no-print-directory fuzz-targets; \
	else echo "fuzz: $(FUZZ_CC) with libFuzzer not found; the fuzz targets are not built"; fi

fuzz-targets: $(FUZZ_BIN)

fuzz: fuzz-build
	sh tests/fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) runs

fuzz-smoke: fuzz-build
	sh tests/fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SMOKE_SECONDS)

sweep: deps
	@$(MAKE) --no-print-directory $(BUILD)/tests/test_random
	TS_RANDOM_CASES=$(SWEEP_CASES) TS_RANDOM_HUGE=1 $(BUILD)/tests/test_random

-include $(wildcard $(FUZZ_BUILD)/obj/*.d)
