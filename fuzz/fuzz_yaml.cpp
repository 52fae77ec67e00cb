// libFuzzer: the YAML rules of scenario files (one document, UTF-8, keys once, depth) and --set.
// The first line of the input is a --set assignment applied to the document of the rest.

#include <cstdint>
#include <string>

#include "scenario/yaml_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t nl = input.find('\n');
  const std::string assignment = nl == std::string::npos ? input : input.substr(0, nl);
  const std::string text = nl == std::string::npos ? "" : input.substr(nl + 1);
  try {
    YAML::Node root = teletwin::ParseYamlText(text, "fuzz.yaml");
    teletwin::YamlSource source{"fuzz.yaml", {}};
    teletwin::ApplyOverride(root, assignment, &source);
    // the strict reader over the result: a map of known keys, numbers, lists
    teletwin::YamlMap map(root, &source, "");
    double d = 0;
    long long i = 0;
    std::vector<double> v;
    std::string s;
    if (map.Has("a")) map.Number("a", d, -1e9, 1e9);
    if (map.Has("b")) map.Integer("b", i, -1000, 1000);
    if (map.Has("c")) map.Numbers("c", v, 0, -1e9, 1e9);
    if (map.Has("d")) map.String("d", s);
    if (auto sub = map.Map("e")) sub->Finish();
    map.Finish();
  } catch (const teletwin::ConfigError&) {
    // the expected outcome of bad input: a message
  }
  return 0;
}
