// Counts the C++ heap allocations (operator new) of a test binary: allocation_counter.cpp
// replaces the global operator new/delete; link the aerowrench_allocation_counter target.
// Eigen's dynamic-size storage uses malloc directly and is not counted.
#pragma once

namespace aerowrench::test {

// Calls of operator new since the program started.
long allocation_count();

}  // namespace aerowrench::test
