#include "detail/YamlPrescan.hpp"

#include <yaml-cpp/eventhandler.h>

#include <sstream>

namespace itplan::io::detail {
namespace {

struct Runaway {
  YAML::Mark mark;
};

class CountingHandler : public YAML::EventHandler {
 public:
  explicit CountingHandler(long budget) : budget_(budget) {}
  int documents = 0;

  void OnDocumentStart(const YAML::Mark& mark) override {
    ++documents;
    spend(mark);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { spend(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { spend(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    spend(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    spend(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    spend(mark);
  }
  void OnMapEnd() override {}

 private:
  void spend(const YAML::Mark& mark) {
    if (--budget_ < 0) throw Runaway{mark};
  }
  long budget_;
};

}  // namespace

PrescanResult prescan_yaml(const std::string& text) {
  // An event needs at least one character of text, except implicit nulls
  // ("key:"), which need a key beside them: three events a character is ample.
  CountingHandler handler(3 * static_cast<long>(text.size()) + 64);
  std::istringstream in(text);
  YAML::Parser parser(in);
  PrescanResult result;
  try {
    while (parser.HandleNextDocument(handler)) {
    }
  } catch (const Runaway& r) {
    result.runaway = true;
    result.runaway_mark = r.mark;
  }
  result.documents = handler.documents;
  return result;
}

}  // namespace itplan::io::detail
