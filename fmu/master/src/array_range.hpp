// Array ranges on the command line: `var[1..3]` stands for var[1], var[2], var[3].
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace aerowrench::cosim {

inline constexpr size_t kMaxRangeElements = 100000;

// The names `name` stands for: itself when it has no `[A..B]`, else one name per index
// A..B (A <= B, unsigned decimal), the text around the brackets kept (`r[1..2].w`: r[1].w,
// r[2].w; only the first range is expanded). Throws std::invalid_argument starting with
// `context` (e.g. the option and its value) when A or B is not a number, the range is
// reversed or it has more than kMaxRangeElements elements.
std::vector<std::string> expand_array_range(const std::string& name, const std::string& context);

}  // namespace aerowrench::cosim
