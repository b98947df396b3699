#pragma once
// Shared declarations of the per-topic binding functions of vfo_py._core.

#include <sstream>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace vfo::bindings {

void bind_math(pybind11::module_& m);
void bind_trajectory(pybind11::module_& m);
void bind_control(pybind11::module_& m);
void bind_estimation(pybind11::module_& m);
void bind_plant(pybind11::module_& m);
void bind_loop(pybind11::module_& m);
void bind_sim(pybind11::module_& m);
void bind_lcm(pybind11::module_& m);

/// "Name(a=1, b=2)" from (field, value) pairs, for the parameter structs' __repr__.
template <typename... Fields>
std::string repr(const char* name, const Fields&... fields) {
  std::ostringstream os;
  os.precision(12);
  os << name << "(";
  bool first = true;
  auto one = [&](const auto& field) {
    os << (first ? "" : ", ") << field.first << "=" << field.second;
    first = false;
  };
  (one(fields), ...);
  os << ")";
  return os.str();
}

}  // namespace vfo::bindings

namespace vfo::bindings {

/// (Hidden visibility, like pybind11 itself: it holds pybind11 objects.)
/// Binds a plain parameter struct: a keyword-only constructor that starts from the C++ defaults
/// and sets each given field (an unknown keyword raises TypeError naming it), read-write fields,
/// and a __repr__ listing them. `fields` names the bound fields in order.
template <typename T>
class __attribute__((visibility("hidden"))) StructBinder {
 public:
  StructBinder(pybind11::module_& m, const char* name, const char* doc)
      : cls_(m, name, doc), name_(name) {}

  template <typename D>
  StructBinder& field(const char* field_name, D T::*member, const char* doc = "") {
    cls_.def_readwrite(field_name, member, doc);
    fields_.append(field_name);
    return *this;
  }

  /// Finishes the binding: installs the keyword initialiser and __repr__.
  pybind11::class_<T> done() {
    pybind11::list fields = fields_;
    std::string name = name_;
    cls_.attr("_fields") = pybind11::tuple(fields);
    cls_.def(pybind11::init([fields, name](const pybind11::kwargs& kwargs) {
               pybind11::object self = pybind11::cast(T{});
               for (auto item : kwargs) {
                 const std::string key = pybind11::str(item.first);
                 if (!fields.contains(pybind11::str(key))) {
                   throw pybind11::type_error(name + "() got an unexpected keyword argument '" +
                                              key + "'");
                 }
                 pybind11::setattr(self, key.c_str(), item.second);
               }
               return self.cast<T>();
             }));
    cls_.def("__repr__", [fields, name](const pybind11::object& self) {
      std::string out = name + "(";
      bool first = true;
      for (auto f : fields) {
        out += (first ? "" : ", ") + std::string(pybind11::str(f)) + "=" +
               std::string(pybind11::repr(self.attr(f)));
        first = false;
      }
      return out + ")";
    });
    return cls_;
  }

 private:
  pybind11::class_<T> cls_;
  std::string name_;
  pybind11::list fields_;
};

}  // namespace vfo::bindings
