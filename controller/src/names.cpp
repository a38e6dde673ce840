// String names of the strategy enums (the names FMU parameters and config files use).
#include "aerowrench/controller/allocator.hpp"
#include "aerowrench/controller/error.hpp"
#include "aerowrench/controller/reference.hpp"
#include "aerowrench/controller/wrench_controller.hpp"

#include <array>
#include <utility>

namespace aerowrench::controller {
namespace {

template <typename Kind, std::size_t N>
Kind parse(const std::array<std::pair<Kind, const char*>, N>& table, const std::string& name,
           const char* what) {
  std::string valid;
  for (const auto& [kind, text] : table) {
    if (name == text) return kind;
    valid += valid.empty() ? "" : ", ";
    valid += text;
  }
  throw ControllerError(std::string("unknown ") + what + " '" + name + "' (valid: " + valid + ")");
}

template <typename Kind, std::size_t N>
const char* name_of(const std::array<std::pair<Kind, const char*>, N>& table, Kind kind) {
  for (const auto& [k, text] : table)
    if (k == kind) return text;
  return "unknown";
}

constexpr std::array<std::pair<AllocatorKind, const char*>, 4> kAllocatorNames{{
    {AllocatorKind::kPseudoInverse, "pseudo_inverse"},
    {AllocatorKind::kNullSpaceShift, "null_space_shift"},
    {AllocatorKind::kBoundedMinNorm, "bounded_min_norm"},
    {AllocatorKind::kWeightedLeastSquares, "weighted_least_squares"},
}};
constexpr std::array<std::pair<ControllerKind, const char*>, 2> kControllerNames{{
    {ControllerKind::kPose, "pose"},
    {ControllerKind::kHybrid, "hybrid"},
}};
constexpr std::array<std::pair<ReferenceKind, const char*>, 3> kReferenceNames{{
    {ReferenceKind::kHover, "hover"},
    {ReferenceKind::kContactProfile, "park_kim_contact"},
    {ReferenceKind::kTognonTrajectory, "tognon_trajectory"},
}};

}  // namespace

AllocatorKind parse_allocator_kind(const std::string& name) {
  return parse(kAllocatorNames, name, "allocator");
}
const char* to_string(AllocatorKind kind) { return name_of(kAllocatorNames, kind); }

ControllerKind parse_controller_kind(const std::string& name) {
  return parse(kControllerNames, name, "controller");
}
const char* to_string(ControllerKind kind) { return name_of(kControllerNames, kind); }

ReferenceKind parse_reference_kind(const std::string& name) {
  return parse(kReferenceNames, name, "reference");
}
const char* to_string(ReferenceKind kind) { return name_of(kReferenceNames, kind); }

}  // namespace aerowrench::controller
