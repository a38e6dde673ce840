#include "array_range.hpp"

#include <charconv>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

bool parse_index(const std::string& text, unsigned long& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, out);
  return !text.empty() && error == std::errc() && ptr == end;
}

}  // namespace

std::vector<std::string> expand_array_range(const std::string& name, const std::string& context) {
  const size_t dots = name.find("..");
  const size_t open = name.rfind('[', dots);
  const size_t close = name.find(']', dots);
  if (dots == std::string::npos || open == std::string::npos || close == std::string::npos ||
      name.find(']', open) < dots) {
    return {name};
  }
  const std::string first_text = name.substr(open + 1, dots - open - 1);
  const std::string last_text = name.substr(dots + 2, close - dots - 2);
  const std::string where = context + ": ";
  unsigned long first = 0, last = 0;
  if (!parse_index(first_text, first) || !parse_index(last_text, last)) {
    throw std::invalid_argument(where + "the range [" + first_text + ".." + last_text +
                                "] is not two unsigned integers");
  }
  if (first > last) {
    throw std::invalid_argument(where + "reversed range (" + first_text + " > " + last_text + ")");
  }
  if (last - first >= kMaxRangeElements) {
    throw std::invalid_argument(where + "more than " + std::to_string(kMaxRangeElements) +
                                " elements");
  }
  const std::string head = name.substr(0, open + 1), tail = name.substr(close);
  std::vector<std::string> names;
  for (unsigned long i = first; i <= last; ++i) names.push_back(head + std::to_string(i) + tail);
  return names;
}

}  // namespace aerowrench::cosim
