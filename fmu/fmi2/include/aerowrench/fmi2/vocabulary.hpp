// The FMI 2.0 vocabulary in one include: variable attributes, call states and the settable
// rule, statuses, number formatting.
#pragma once

#include "aerowrench/fmi2/call_state.hpp"
#include "aerowrench/fmi2/number_format.hpp"
#include "aerowrench/fmi2/status.hpp"
#include "aerowrench/fmi2/variable.hpp"
