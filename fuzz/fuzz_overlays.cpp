// libFuzzer: one line of overlays.jsonl (its `overlays` and `viewpoint`), read strictly.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "scenario/overlay_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return 0;
  try {
    if (j.contains("overlays")) teletwin::OverlaysFromJson(j["overlays"], 2);
    if (j.contains("viewpoint")) teletwin::CameraFromJson(j["viewpoint"]);
  } catch (const std::runtime_error&) {
    // the expected outcome of bad input: a message naming the field
  }
  return 0;
}
