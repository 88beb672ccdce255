// The plain mesh readers (tmq-param's input): the first byte picks OBJ, OFF or PLY.
#include "formats/obj_io.h"
#include "formats/off_io.h"
#include "formats/ply_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = tmq::fuzz::bytes(data + 1, size - 1);
  return tmq::fuzz::refuse_or_accept([&] {
    switch (data[0] % 3) {
      case 0: tmq::read_obj(text, "fuzz.obj"); break;
      case 1: tmq::read_off(text, "fuzz.off"); break;
      default: tmq::read_ply(text, "fuzz.ply"); break;
    }
  });
}
