// A binding: the variables of one FMU mapped to the fields of one library struct S, written
// once as a table of fields and used three ways:
//   read(values, s)   value store -> S (parameters, inputs),
//   write(s, values)  S -> value store (outputs, and the library defaults for the defaults test),
//   name(s, field)    the FMU's structured name of the value `field` points at in s.
// A library error may name the value that failed by pointing at it (field(), as
// aerowrench::ParameterError does); name() turns that address into the FMU name, so that the
// error reaches the user as "gain[1] = -1 ..." without rewriting the library's text
// (rethrow_named). The binding keeps no pointers into any S: it works for the struct the
// adapter filled and for the copy a library object keeps.
//
// A field is a scalar (name) or a group name[1..N] in the generated value-reference arrays, and
// one of: Real values at consecutive addresses (optionally only the first `live` of them exist:
// channels beyond a count known at run time are ignored when read and written as 0); a
// quaternion in the model descriptions' (w, x, y, z) order stored as Eigen's (x, y, z, w);
// a Boolean; or a converted value with its own read/write functions (strings, integers).
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerowrench/fmu/value_store.hpp"

namespace aerowrench::fmu {

template <class S>
class Binding {
 public:
  enum class Layout { Consecutive, Wxyz };
  struct Field {
    const fmi2ValueReference* refs;
    int size;
    Layout layout = Layout::Consecutive;
    double* (*real)(S&) = nullptr;    // a Real group: its first value
    int (*live)(const S&) = nullptr;  // how many of a Real group's values exist (nullptr: all)
    bool* (*flag)(S&) = nullptr;      // a Boolean
    void (*read)(const ValueStore&, fmi2ValueReference, S&) = nullptr;  // anything else
    void (*write)(const S&, fmi2ValueReference, ValueStore&) = nullptr;
  };

  using RealAt = double* (*)(S&);

  static Field real(const fmi2ValueReference& vr, RealAt at) {
    return Field{&vr, 1, Layout::Consecutive, at};
  }
  template <int N>
  static Field real(const fmi2ValueReference (&refs)[N], RealAt at) {
    return Field{refs, N, Layout::Consecutive, at};
  }
  template <int N>
  static Field channels(const fmi2ValueReference (&refs)[N], RealAt at, int (*live)(const S&)) {
    return Field{refs, N, Layout::Consecutive, at, live};
  }
  static Field wxyz(const fmi2ValueReference (&refs)[4], RealAt xyzw) {
    return Field{refs, 4, Layout::Wxyz, xyzw};
  }
  static Field boolean(const fmi2ValueReference& vr, bool* (*at)(S&)) {
    Field f{&vr, 1};
    f.flag = at;
    return f;
  }
  static Field converted(const fmi2ValueReference& vr,
                         void (*read)(const ValueStore&, fmi2ValueReference, S&),
                         void (*write)(const S&, fmi2ValueReference, ValueStore&)) {
    Field f{&vr, 1};
    f.read = read;
    f.write = write;
    return f;
  }

  Binding(const ModelInfo& info, std::initializer_list<Field> fields)
      : info_(info), fields_(fields) {}

  void read(const ValueStore& values, S& s) const {
    for (const Field& f : fields_) {
      if (f.real != nullptr) {
        double* first = f.real(s);
        const int n = f.live != nullptr ? f.live(s) : f.size;
        for (int k = 0; k < n; ++k) first[offset(f, k)] = values.real(f.refs[k]);
      } else if (f.flag != nullptr) {
        *f.flag(s) = values.boolean(f.refs[0]);
      } else {
        f.read(values, f.refs[0], s);
      }
    }
  }

  void write(const S& s, ValueStore& values) const {
    S& fields = const_cast<S&>(s);  // only to take the fields' addresses; nothing is written
    for (const Field& f : fields_) {
      if (f.real != nullptr) {
        const double* first = f.real(fields);
        const int n = f.live != nullptr ? f.live(s) : f.size;
        for (int k = 0; k < f.size; ++k)
          values.set_real(f.refs[k], k < n ? first[offset(f, k)] : 0.0);
      } else if (f.flag != nullptr) {
        values.set_boolean(f.refs[0], *f.flag(fields));
      } else {
        f.write(s, f.refs[0], values);
      }
    }
  }

  // The FMU name of the Real value `field` points at in s: "name[k]", or the group's "name"
  // when `count` > 1 values from the group's first are meant; "" when no field of this
  // binding holds it.
  std::string name(const S& s, const double* field, int count = 1) const {
    S& fields = const_cast<S&>(s);  // only to take the fields' addresses
    for (const Field& f : fields_) {
      if (f.real == nullptr) continue;
      const double* first = f.real(fields);
      for (int k = 0; k < f.size; ++k) {
        if (first + offset(f, k) != field) continue;
        const std::string element = find_variable(info_, f.refs[k])->name;
        if (count <= 1) return element;
        return element.substr(0, element.find('['));
      }
    }
    return "";
  }

  const std::vector<Field>& fields() const { return fields_; }
  const ModelInfo& info() const { return info_; }

 private:
  static int offset(const Field& f, int k) { return f.layout == Layout::Wxyz ? (k + 3) % 4 : k; }

  const ModelInfo& info_;
  std::vector<Field> fields_;
};

// Where an FMU's start value differs from the library default, and why; and a library field
// the FMU does not expose, and why. Each adapter keeps one table of each beside its bindings,
// and a test checks them against the bindings (tests/fmu/interface/binding_test.cpp).
struct StartValueDifference {
  const char* variable;
  const char* reason;
};
struct NotExposed {
  const char* field;  // the library's name of the field
  const char* reason;
};

// Runs f(); a library error E that points at a field of s (E::field(), E::field_count(),
// E::reason(), and E::see_also(): another field the check involves, or nullptr) is thrown again
// as std::invalid_argument naming the FMU variables instead of the library fields. Other
// errors pass unchanged.
template <class E, class S, class F>
void rethrow_named(const Binding<S>& binding, const S& s, F&& f) {
  try {
    f();
  } catch (const E& e) {
    const std::string name =
        e.field() != nullptr ? binding.name(s, e.field(), e.field_count()) : std::string();
    const std::string also =
        e.see_also() != nullptr ? binding.name(s, e.see_also()) : std::string();
    if (name.empty() || (e.see_also() != nullptr && also.empty())) throw;
    throw std::invalid_argument(name + e.reason() + (also.empty() ? "" : " (see " + also + ")"));
  }
}

}  // namespace aerowrench::fmu
