// The T-mesh reader, and for a quantized T-mesh the quantization check that
// tmq-metrics and tmq-embed run on what they read.
#include "formats/quantization_check.h"
#include "formats/tmesh.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return tmq::fuzz::refuse_or_accept([&] {
    const tmq::TMesh t = tmq::read_tmesh(tmq::fuzz::bytes(data, size), "fuzz.tmesh");
    if (t.quantized()) tmq::check_quantization(t);
  });
}
