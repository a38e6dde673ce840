// The --design option of aerowrench-cosim: one design file for every component with a `design`
// String parameter (both drone FMUs), resolved against the working folder (file_parameter.hpp).
#include "file_parameter.hpp"

namespace aerowrench::drone {
namespace {

const bool registered =
    cosim::register_file_parameter({"--design", "design", "FILE",
                                    "the design of every component with a `design` parameter\n"
                                    "(FILE relative to the working folder; --set overrides it)"});

}  // namespace
}  // namespace aerowrench::drone
