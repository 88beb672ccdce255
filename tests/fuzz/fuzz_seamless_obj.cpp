// The seamless OBJ reader and its sanitizer: read_obj, then make_seamless_mesh.
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return tmq::fuzz::refuse_or_accept([&] { tmq::make_seamless_mesh(tmq::read_obj(tmq::fuzz::bytes(data, size), "fuzz.obj")); });
}
