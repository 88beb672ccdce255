// The layout reader (tmq-embed's output, tmq-metrics layout's input).
#include "formats/layout.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return tmq::fuzz::refuse_or_accept([&] { tmq::read_layout(tmq::fuzz::bytes(data, size), "fuzz.layout"); });
}
