// The PNG reader of tmq-metrics image.
#include "tests/fuzz/fuzz_util.h"
#include "tools/metrics/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return tmq::fuzz::refuse_or_accept([&] { tmq::decode_png(tmq::fuzz::bytes(data, size), "fuzz.png"); });
}
