# trainsim - GNU Makefile.
#   make            build/libtrainsim.a and build/trainsim
#   make run        the main job on the shipped data, results under out/
#   make test       every test, plainly and under ASan/UBSan; ends with "N passed, N failed"
#   make bench      benchmarks (not part of the tests)
#   make mutants    plant small bugs one at a time; report which tests catch each
#   make deps       install the Debian packages building and running need (as root)
#   make test-deps  those and the test tools (valgrind, clang's libFuzzer, perl, python3)
#   make SANITIZE=address,undefined test   the same tests under ASan/UBSan in build/san/

CC      ?= cc
SANITIZE ?=
ifeq ($(SANITIZE),)
BUILD   := build
SANFLAGS :=
else
BUILD   := build/san
SANFLAGS := -fsanitize=$(SANITIZE) -fno-omit-frame-pointer -fno-sanitize-recover=all
endif

# SUNDIALS ships no .pc file on Debian: flags are overridable variables.
SUNDIALS_CFLAGS ?=
SUNDIALS_LIBS   ?= -lsundials_cvode -lsundials_nvecserial
# NLopt, libyaml, cairo and fontconfig (plot_kit.c frees its caches at exit)
# through pkg-config (evaluated when used, after `make deps`).
PKG_CFLAGS = $(shell pkg-config --cflags nlopt yaml-0.1 cairo fontconfig 2>/dev/null)
PKG_LIBS   = $(shell pkg-config --libs nlopt yaml-0.1 cairo fontconfig 2>/dev/null || echo -lnlopt -lyaml -lcairo -lfontconfig)

WARN    := -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion \
           -Wstrict-prototypes -Wmissing-prototypes -Wformat=2 -Wundef
CFLAGS  ?= -O2 -g
ALL_CFLAGS = -std=c11 -D_POSIX_C_SOURCE=200809L -pthread $(WARN) $(CFLAGS) $(SANFLAGS) -MMD -MP
LIBS     = $(SUNDIALS_LIBS) $(PKG_LIBS) -lm -pthread
LDFLAGS ?=

LIB_SRC := $(filter-out src/main.c src/cli_%.c,$(wildcard src/*.c))
CLI_SRC := src/main.c $(wildcard src/cli_*.c)
LIB_OBJ := $(LIB_SRC:src/%.c=$(BUILD)/obj/%.o)
CLI_OBJ := $(CLI_SRC:src/%.c=$(BUILD)/obj/%.o)
UNIT_SRC := $(wildcard tests/unit/test_*.c)
UNIT_BIN := $(UNIT_SRC:tests/unit/%.c=$(BUILD)/tests/%)
BENCH_SRC := $(wildcard bench/*.c)
BENCH_BIN := $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)

# Debian packages: what `make`, `make run` and `make bench` need (a C
# compiler and the libraries above, each with its runtime), and what the
# tests add: valgrind (the golden cases under it), clang with libFuzzer
# (the fuzz targets), perl (tests/kill_mid_write.pl), python3
# (tools/mutants.py, tools/readme_outputs.py).
DEB_RUN_PKGS  := gcc libc6-dev pkg-config libsundials-dev libnlopt-dev libyaml-dev libcairo2-dev \
                 libfontconfig-dev
DEB_TEST_PKGS := valgrind clang libclang-rt-14-dev perl python3

.PHONY: all deps test-deps run test tests-bin bench mutants clean
all: $(BUILD)/libtrainsim.a $(BUILD)/trainsim

deps:
	@sh tools/deps.sh $(DEB_RUN_PKGS)

test-deps:
	@sh tools/deps.sh $(DEB_RUN_PKGS) $(DEB_TEST_PKGS)

$(BUILD)/obj/%.o: src/%.c | $(BUILD)/obj
	$(CC) $(ALL_CFLAGS) -Iinclude -Isrc $(SUNDIALS_CFLAGS) $(PKG_CFLAGS) -c $< -o $@

# the CLI sees only the public headers
$(BUILD)/obj/main.o $(BUILD)/obj/cli_%.o: ALL_CFLAGS += -Wno-missing-prototypes
$(BUILD)/obj/main.o: src/main.c | $(BUILD)/obj
	$(CC) $(ALL_CFLAGS) -Iinclude -c $< -o $@
$(BUILD)/obj/cli_%.o: src/cli_%.c | $(BUILD)/obj
	$(CC) $(ALL_CFLAGS) -Iinclude -c $< -o $@

$(BUILD)/libtrainsim.a: $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

$(BUILD)/trainsim: $(CLI_OBJ) $(BUILD)/libtrainsim.a
	$(CC) $(SANFLAGS) $(LDFLAGS) $(CLI_OBJ) $(BUILD)/libtrainsim.a $(LIBS) -o $@

$(BUILD)/tests/%: tests/unit/%.c tests/unit/check.h $(BUILD)/libtrainsim.a | $(BUILD)/tests
	$(CC) $(ALL_CFLAGS) -Wno-missing-prototypes -Iinclude -Isrc -Itests/unit $(SUNDIALS_CFLAGS) \
	  $(PKG_CFLAGS) $< $(BUILD)/libtrainsim.a $(SANFLAGS) $(LDFLAGS) $(LIBS) -o $@

# The physics needs no solver: test_physics links without SUNDIALS, so a
# reference to it from physics.c or anything physics.c uses (the statics
# of load transfer, pitch_static.c) fails `make tests-bin`.
$(BUILD)/tests/test_physics: private LIBS = $(PKG_LIBS) -lm -pthread

$(BUILD)/bench/%: bench/%.c $(BUILD)/libtrainsim.a | $(BUILD)/bench
	$(CC) $(ALL_CFLAGS) -Wno-missing-prototypes -Iinclude -Isrc $< $(BUILD)/libtrainsim.a \
	  $(SANFLAGS) $(LDFLAGS) $(LIBS) -o $@

$(BUILD)/obj $(BUILD)/tests $(BUILD)/bench:
	mkdir -p $@

run: deps
	@$(MAKE) --no-print-directory all
	sh tools/run_demo.sh $(BUILD)/trainsim

# `make test` runs every test twice: plainly, with the golden cases under
# valgrind (a memory error or a definite leak fails them) and a short fuzz
# run of every reader, then the same unit and golden tests built with ASan
# and UBSan (build/san/), less the runner's self-test (it tests no build);
# its closing lines add both up, each kind apart (tests/summary.awk), the
# last "N passed, N failed".  With SANITIZE=... it runs only the sanitizer
# build of the tests.
SAN_DEFAULT := address,undefined
test: test-deps
	@$(MAKE) --no-print-directory all $(UNIT_BIN)
ifeq ($(SANITIZE),)
	@$(MAKE) --no-print-directory fuzz-build
	@VALGRIND=1 FUZZ_DIR=$(FUZZ_BUILD) FUZZ_SECONDS=3 sh tests/run.sh $(BUILD) "" \
		>$(BUILD)/test-plain.log 2>&1; rc=$$?; cat $(BUILD)/test-plain.log; \
		[ $$rc -eq 0 ] || { echo "the plain tests failed (log: $(BUILD)/test-plain.log)"; exit 1; }
	@echo "# the same tests under ASan and UBSan ($(SAN_DEFAULT)), in build/san/"
	@$(MAKE) --no-print-directory SANITIZE=$(SAN_DEFAULT) all tests-bin >/dev/null
	@TS_SELFTEST=0 sh tests/run.sh build/san "$(SAN_DEFAULT)" >build/san/test-san.log 2>&1; rc=$$?; \
		sed 's/^/# san: /' build/san/test-san.log | grep -v '^# san: # unit' ; \
		[ $$rc -eq 0 ] || { echo "the sanitizer tests failed (log: build/san/test-san.log)"; exit 1; }
	@awk -f tests/summary.awk $(BUILD)/test-plain.log build/san/test-san.log
else
	sh tests/run.sh $(BUILD) "$(SANITIZE)"
endif

tests-bin: $(UNIT_BIN)

bench: deps
	@$(MAKE) --no-print-directory all $(BENCH_BIN)
	sh bench/run.sh $(BUILD)

# make mutants: plant each small bug of tests/mutants/list.txt in a scratch
# copy, one at a time, and report which tests catch it (not part of make test)
mutants: test-deps
	python3 tools/mutants.py

clean:
	rm -rf build

-include $(wildcard $(BUILD)/obj/*.d $(BUILD)/tests/*.d)
# fuzz targets (make fuzz), kept beside their sources
-include tests/fuzz/fuzz.mk
