// libFuzzer target: bytes → a pour checkpoint (the state file phipack-pour resumes from) →
// load_checkpoint into a small pour. The contract: a damaged or foreign state throws
// invalid_input and leaves the pour as it was; one that loads saves back to a text that loads
// again to the same state (save → load → save is a fixed point).
#include <phipack/pour/checkpoint.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

phipack::pour::Pouring& pour() {
  static phipack::pour::Pouring p = [] {
    phipack::pour::Options o;
    o.container = {600, 600, 600};
    o.compact = phipack::pour::Compaction::none;  // the options the corpus's states were saved under
    return phipack::pour::Pouring(o);
  }();
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& p = pour();
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string before = phipack::pour::save_checkpoint(p);
  try {
    phipack::pour::load_checkpoint(p, text);
  } catch (const phipack::invalid_input&) {
    if (phipack::pour::save_checkpoint(p) != before) {
      std::fprintf(stderr, "contract failed: a refused checkpoint changed the pour\n");
      std::abort();
    }
    return 0;
  }
  const std::string saved = phipack::pour::save_checkpoint(p);
  phipack::pour::load_checkpoint(p, saved);
  if (phipack::pour::save_checkpoint(p) != saved) {
    std::fprintf(stderr, "contract failed: save -> load -> save changed the state\n%s\n", saved.c_str());
    std::abort();
  }
  return 0;
}
