// The message of the exception of type E that f() throws, or "no error"; an exception of any
// other type propagates and fails the test.
#pragma once

#include <string>

namespace aerowrench::test {

template <class E, class F>
std::string error_text(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace aerowrench::test
