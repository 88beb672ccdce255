// The LP solution reader of tmq-quantize apply (lp_solve -S4 output, CBC, plain).
#include "tests/fuzz/fuzz_util.h"
#include "tools/quantize/solution_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return tmq::fuzz::refuse_or_accept([&] { tmq::read_solution(tmq::fuzz::bytes(data, size), "fuzz.sol"); });
}
