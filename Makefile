# tmq — coarse quad layouts by constrained T-mesh quantization.
# `make` builds every tool into bin/; see README.md for the other targets.
#
# Layout the build relies on (nothing needs editing when a file is added):
#   formats/*.cpp                  -> $(BUILD)/libtmq_formats.a   (data model, I/O)
#   tools/<t>/*.cpp but main.cpp   -> $(BUILD)/libtmq_<t>.a       (algorithms)
#   tools/<t>/main.cpp             -> $(BINDIR)/tmq-<t>           (thin CLI)
#   tests/unit/*.cpp               -> $(BUILD)/unit_tests         (GoogleTest)
# BUILD and BINDIR may be overridden (e.g. parallel work trees: make BUILD=build-x).

BUILD  ?= build
BINDIR ?= bin
PREFIX ?= /usr/local
CXX    ?= g++
OPT    ?= -O2
CXXFLAGS ?= $(OPT) -g0
override CXXFLAGS += -std=c++20 -Wall -Wextra -I. -I/usr/include/eigen3 -MMD -MP
LDLIBS_ALL := -lCbcSolver -lCbc -lCgl -lOsiClp -lOsi -lClp -lCoinUtils -llpsolve55 -lcolamd -ldl -lpng -lgmp -lmpfr -lpthread
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)

TOOLS       := $(sort $(notdir $(patsubst %/,%,$(dir $(wildcard tools/*/main.cpp)))))
FORMATS_SRC := $(sort $(wildcard formats/*.cpp))
FORMATS_OBJ := $(FORMATS_SRC:%.cpp=$(BUILD)/%.o)
FORMATS_LIB := $(BUILD)/libtmq_formats.a
tool_src     = $(filter-out tools/$(1)/main.cpp,$(sort $(wildcard tools/$(1)/*.cpp)))
TOOL_LIBS   := $(foreach t,$(TOOLS),$(BUILD)/libtmq_$(t).a)
BINS        := $(foreach t,$(TOOLS),$(BINDIR)/tmq-$(t))
UNIT_SRC    := $(sort $(wildcard tests/unit/*.cpp))
UNIT_OBJ    := $(UNIT_SRC:%.cpp=$(BUILD)/%.o)
UNIT_BIN    := $(BUILD)/unit_tests
ALL_LIBS     = -Wl,--start-group $(TOOL_LIBS) $(FORMATS_LIB) -Wl,--end-group

.PHONY: all deps test unit e2e demo bench bench-quick bench-scale clean install help fuzz fuzz-build asan
.DEFAULT_GOAL := all

all: $(BINS)

help:
	@echo "make            build every tool into $(BINDIR)/"
	@echo "make deps       install missing Debian packages (apt-get; idempotent)"
	@echo "make test       unit tests (GoogleTest) + end-to-end tests (Bats, JOBS=$(JOBS) at a time)"
	@echo "make demo       run the whole pipeline on the default model into out/demo/"
	@echo "make bench      the paper's Tables 1 and 2 (with the QGP baseline), solvers, scaling into out/bench/ (< 30 min)"
	@echo "make bench-quick  the same on a small set of models (< 3 min)"
	@echo "make bench-scale  tmq-quantize at BRAIN scale: ILP sizes, solvers side by side (scripts/bench_scale.sh)"
	@echo "make fuzz       libFuzzer + ASan/UBSan on every reader, FUZZ_SECONDS each (default 60)"
	@echo "make asan       build with ASan + UBSan into build-asan/, run the unit tests, Bats (JOBS at a time) and the demo"
	@echo "make install    install the tools and scripts/tmq-run into PREFIX/bin (PREFIX=$(PREFIX))"
	@echo "make clean      remove build/, bin/ and out/"

deps:
	@bash scripts/deps.sh

$(BUILD)/%.o: %.cpp
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) -c $< -o $@

$(FORMATS_LIB): $(FORMATS_OBJ)
	@mkdir -p $(@D)
	@rm -f $@
	ar rcs $@ $^

# A tool links its own library, the libraries it declares in USES_<tool>
# (other tools' algorithms it calls), and formats.
USES_metrics  ?=
USES_embed    ?=
USES_quantize ?= embed
USES_param    ?= trace quantize embed
USES_repair   ?= param
uses = $(foreach u,$(USES_$(1)),$(BUILD)/libtmq_$(u).a)

define TOOL_RULES
$(BUILD)/libtmq_$(1).a: $(patsubst %.cpp,$(BUILD)/%.o,$(call tool_src,$(1)))
	@mkdir -p $$(@D)
	@rm -f $$@
	ar rcs $$@ $$^
$(BINDIR)/tmq-$(1): $(BUILD)/tools/$(1)/main.o $(BUILD)/libtmq_$(1).a $(call uses,$(1)) $(FORMATS_LIB)
	@mkdir -p $$(@D)
	$(CXX) $(CXXFLAGS) $$< -o $$@ -Wl,--start-group $$(filter %.a,$$^) -Wl,--end-group $(LDLIBS_ALL)
endef
$(foreach t,$(TOOLS),$(eval $(call TOOL_RULES,$(t))))

$(UNIT_BIN): $(UNIT_OBJ) $(TOOL_LIBS) $(FORMATS_LIB)
	$(CXX) $(CXXFLAGS) $(UNIT_OBJ) -o $@ $(ALL_LIBS) -lgtest -lgtest_main $(LDLIBS_ALL)

unit: $(UNIT_BIN)
	$(UNIT_BIN) --gtest_brief=1

# The Bats files run JOBS at a time, and the tests within a file too (bats --jobs, which
# needs GNU parallel: without it, one test at a time, said on stderr); 99-machine.bats
# checks what the whole suite left behind, so it runs alone, after the others. `make asan`
# runs the same (E2E_RUN) on its own binaries (TMQ_BIN).
E2E_FILES := $(filter-out tests/e2e/99-machine.bats,$(sort $(wildcard tests/e2e/*.bats)))
E2E_LAST  := tests/e2e/99-machine.bats
define E2E_RUN
rc=0; \
if [ "$(JOBS)" -gt 1 ] && command -v parallel >/dev/null 2>&1; then \
  echo "bats --jobs $(JOBS) --print-output-on-failure tests/e2e/*.bats (but $(E2E_LAST))"; \
  bats --jobs $(JOBS) --print-output-on-failure $(E2E_FILES) || rc=1; \
else \
  [ "$(JOBS)" -gt 1 ] && echo "e2e: GNU parallel not found (Debian: parallel; make deps installs it): one test at a time" >&2; \
  echo "bats --print-output-on-failure tests/e2e/*.bats (but $(E2E_LAST))"; \
  bats --print-output-on-failure $(E2E_FILES) || rc=1; \
fi; \
echo "bats --print-output-on-failure $(E2E_LAST)"; \
bats --print-output-on-failure $(E2E_LAST) || rc=1; \
exit $$rc
endef
e2e: $(BINS)
	@$(E2E_RUN)

test: deps
	@$(MAKE) --no-print-directory -j$(JOBS) all $(UNIT_BIN)
	@$(MAKE) --no-print-directory unit
	@$(MAKE) --no-print-directory e2e

demo: deps
	@$(MAKE) --no-print-directory -j$(JOBS) all
	bash scripts/demo.sh

bench: deps
	@bash scripts/deps.sh bench
	@$(MAKE) --no-print-directory -j$(JOBS) all
	bash scripts/bench.sh

bench-quick: deps
	@bash scripts/deps.sh bench
	@$(MAKE) --no-print-directory -j$(JOBS) all
	BENCH_QUICK=1 BENCH_OUT=$(CURDIR)/out/bench-quick bash scripts/bench.sh

bench-scale: deps
	@bash scripts/deps.sh bench
	@$(MAKE) --no-print-directory -j$(JOBS) all
	bash scripts/bench_scale.sh

# --- sanitizers and fuzzing (clang's libFuzzer; each in its own build folder)
SAN_FLAGS   := -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
FUZZ_SRC    := $(sort $(wildcard tests/fuzz/fuzz_*.cpp))
FUZZ_BINS    = $(FUZZ_SRC:tests/fuzz/%.cpp=$(BUILD)/fuzz/%)

# the readers live in formats/, tools/quantize (LP solutions) and tools/metrics (PNG)
FUZZ_LIBS    = $(BUILD)/tools/quantize/solution_reader.o $(BUILD)/tools/metrics/image.o $(FORMATS_LIB)
$(BUILD)/fuzz/%: tests/fuzz/%.cpp $(FUZZ_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) -fsanitize=fuzzer $< -o $@ -Wl,--start-group $(FUZZ_LIBS) -Wl,--end-group $(LDLIBS_ALL)

fuzz-build: $(FUZZ_BINS)

fuzz:
	@bash scripts/deps.sh fuzz
	@$(MAKE) --no-print-directory -j$(JOBS) BUILD=build-fuzz BINDIR=build-fuzz/bin CXX=clang++ \
	  CXXFLAGS="-O1 -g $(SAN_FLAGS) -fsanitize=fuzzer-no-link" fuzz-build
	bash scripts/fuzz.sh build-fuzz/fuzz

asan: deps
	@$(MAKE) --no-print-directory -j$(JOBS) BUILD=build-asan BINDIR=build-asan/bin CXXFLAGS="-O1 -g $(SAN_FLAGS)" \
	  all build-asan/unit_tests
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 build-asan/unit_tests --gtest_brief=1
	@export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 TMQ_BIN=$(CURDIR)/build-asan/bin; \
	  echo "TMQ_BIN=$$TMQ_BIN (ASan + UBSan)"; $(E2E_RUN)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 TMQ_BIN=$(CURDIR)/build-asan/bin \
	  DEMO_OUT=$(CURDIR)/out/asan-demo bash scripts/demo.sh

install: all
	install -d $(DESTDIR)$(PREFIX)/bin
	install -m 755 $(BINS) $(DESTDIR)$(PREFIX)/bin/
	install -m 755 scripts/tmq-run $(DESTDIR)$(PREFIX)/bin/

clean:
	rm -rf $(BUILD) $(BINDIR) out build-asan build-fuzz

-include $(FORMATS_OBJ:.o=.d) $(UNIT_OBJ:.o=.d) $(foreach t,$(TOOLS),$(patsubst %.cpp,$(BUILD)/%.d,$(wildcard tools/$(t)/*.cpp)))
