// The `analysis` object of a design file: cond F, balance, omniplus test, hover feasibility (an LP
// at the eq. 15 wrench, valid for any rank of F), force efficiencies (Park & Kim eq. 24), AW_f
// extents and zero-torque reach (Figs. 5-7), single and double rotor failures (rotor_failures.hpp)
// and, when a task is given, the containment margin and the LP verification of RW_total inside AW.
#pragma once

#include "aerowrench/design/design.hpp"
#include "aerowrench/design/required_wrench.hpp"
#include "aerowrench/optimise/verification.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace aerowrench::optimise {

nlohmann::json analyse_design(const Design& design, const std::optional<RequiredWrenchSet>& task,
                              const VerificationOptions& options = {});
// The task a design's provenance records ("task": {mass-free F_h, contact force}), if any.
std::optional<RequiredWrenchSet> task_from_provenance(const Design& design);
nlohmann::json task_to_json(const RequiredWrenchSet& rw);
// A readable table of an analysis object.
std::string analysis_table(const nlohmann::json& analysis);

}  // namespace aerowrench::optimise
