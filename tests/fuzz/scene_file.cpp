// libFuzzer target: bytes → a platform scene file (JSON) → scene_from_json and validate. The
// contract: a scene is read and validated, or refused with std::invalid_argument (phipack's
// invalid_input is one) that says why; no other exception, no crash, no allocation sized by the
// input before it is checked. Files a scene names are looked for in a folder that does not exist.
#include <phipack/platform/scene_file.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;  // not JSON: read_scene says so (tested in the CLI test)
  try {
    const auto scene = phipack::platform::scene_from_json(j, "/nonexistent-phipack-fuzz");
    phipack::platform::validate(scene);
  } catch (const std::invalid_argument&) {
    // refused with a sentence
  } catch (const std::exception& e) {
    std::fprintf(stderr, "contract failed: a scene refused with %s, not invalid_argument\n", e.what());
    std::abort();
  }
  return 0;
}
