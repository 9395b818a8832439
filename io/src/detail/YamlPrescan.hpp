// A first pass over the YAML events before yaml-cpp builds its node tree: it
// counts documents and events and stops the parser, with the position, when
// they exceed what the text's size allows. yaml-cpp 0.7 can loop forever,
// emitting nodes, on some malformed inputs; building the tree would then
// exhaust memory.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace itplan::io::detail {

struct PrescanResult {
  int documents = 0;
  bool runaway = false;  // the parser emitted more events than the text can hold
  YAML::Mark runaway_mark;
};

// Throws YAML::Exception (syntax errors) like yaml-cpp's own loading.
PrescanResult prescan_yaml(const std::string& text);

}  // namespace itplan::io::detail
