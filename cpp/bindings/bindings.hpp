#pragma once
// Shared declarations of the per-topic binding functions of vfo_py._core.

#include <array>
#include <cstddef>
#include <functional>
#include <sstream>
#include <string>
#include <utility>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "vfo/config/experiment_config.hpp"
#include "vfo/config/range_check.hpp"

namespace vfo::bindings {

void bind_math(pybind11::module_& m);
void bind_trajectory(pybind11::module_& m);
void bind_control(pybind11::module_& m);
void bind_estimation(pybind11::module_& m);
void bind_plant(pybind11::module_& m);
void bind_loop(pybind11::module_& m);
void bind_sim(pybind11::module_& m);
void bind_config(pybind11::module_& m);
void bind_lcm(pybind11::module_& m);
void bind_vision(pybind11::module_& m);

/// A list of kind names (kTrackerKinds, …) as a Python tuple of str.
template <std::size_t N>
pybind11::tuple names(const std::array<const char*, N>& list) {
  pybind11::tuple out(N);
  for (std::size_t i = 0; i < N; ++i) out[i] = pybind11::str(list[i]);
  return out;
}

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
/// and sets each given field, read-write fields, __repr__, __copy__ and __deepcopy__. `fields`
/// names the bound fields in order. The constructor raises TypeError naming an unknown keyword
/// or a value of the wrong type for its field, and ValueError when the struct's validator (the
/// check the component that uses it runs at construction) or the field's plausibility range (the
/// structs of the configuration file, config_fields.hpp) rejects a value; both messages name
/// the field. Assigning a field afterwards is checked when a component is built from the struct.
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

  /// Binds every field of T's field list (config_fields.hpp: visit_members, else visit) in its
  /// order, each documented with its meaning, unit and range, so that no field of a configuration
  /// struct is listed here. Each property reads and writes the field at its offset in T.
  StructBinder& fields_from_list() {
    ListBinder walk{*this};
    if constexpr (config_fields::has_members<T>::value) {
      config_fields::visit_members(walk, walk.prototype);
    } else {
      static_assert(config_fields::has_fields<T>::value, "fields_from_list: T has no field list");
      config_fields::visit(walk, walk.prototype);
    }
    return *this;
  }

  /// `check(value)` throws std::invalid_argument naming the bad field (becomes ValueError).
  StructBinder& validator(std::function<void(const T&)> check) {
    validator_ = std::move(check);
    return *this;
  }

  /// Finishes the binding: installs the keyword initialiser and __repr__.
  pybind11::class_<T> done() {
    pybind11::list fields = fields_;
    std::string name = name_;
    std::function<void(const T&)> check = validator_;
    cls_.attr("_fields") = pybind11::tuple(fields);
    cls_.def(pybind11::init([fields, name, check](const pybind11::kwargs& kwargs) {
               pybind11::object self = pybind11::cast(T{});
               for (auto item : kwargs) {
                 const std::string key = pybind11::str(item.first);
                 if (!fields.contains(pybind11::str(key))) {
                   throw pybind11::type_error(name + "() got an unexpected keyword argument '" +
                                              key + "'");
                 }
                 try {
                   pybind11::setattr(self, key.c_str(), item.second);
                 } catch (const pybind11::error_already_set& e) {
                   if (!e.matches(PyExc_TypeError)) throw;
                   const pybind11::object current = self.attr(key.c_str());
                   throw pybind11::type_error(
                       name + "." + key + ": expected " +
                       std::string(pybind11::str(pybind11::type::of(current).attr("__name__"))) + ", got " +
                       std::string(pybind11::repr(item.second)) + " (" +
                       std::string(pybind11::str(pybind11::type::of(item.second).attr("__name__"))) + ")");
                 }
               }
               T value = self.cast<T>();
               if (check) check(value);
               if constexpr (config_fields::has_fields<T>::value) check_plausible(value, name.c_str());
               return value;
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
    cls_.def("__copy__", [](const T& self) { return T(self); });
    cls_.def("__deepcopy__", [](const T& self, const pybind11::dict&) { return T(self); },
             pybind11::arg("memo"));
    return cls_;
  }

 private:
  // The visitor of fields_from_list(): one property per field, found by its offset in a prototype.
  struct ListBinder {
    StructBinder& binder;
    T prototype{};

    template <typename D>
    void operator()(const char* key, D& field, const char* unit, const char* meaning,
                    const config_fields::Range& range = config_fields::kNoRange) {
      std::string doc = meaning;
      if (std::string(unit) != "-") doc += std::string(" [") + unit + "]";
      if (range.bounded()) doc += "; plausible range " + config_fields::range_text(range) + " (" + range.why + ")";
      add(key, field, doc);
    }
    template <typename D>
    void member(const char* key, D& field, const char* meaning) {
      add(key, field, meaning);
    }
    template <typename D>
    void add(const char* key, D& field, const std::string& doc) {
      const std::ptrdiff_t offset = reinterpret_cast<char*>(&field) - reinterpret_cast<char*>(&prototype);
      auto at = [offset](T& self) -> D& { return *reinterpret_cast<D*>(reinterpret_cast<char*>(&self) + offset); };
      binder.cls_.def_property(
          key, [at](T& self) -> const D& { return at(self); },
          [at](T& self, const D& value) { at(self) = value; }, doc.c_str());
      binder.fields_.append(key);
    }
  };

  pybind11::class_<T> cls_;
  std::string name_;
  pybind11::list fields_;
  std::function<void(const T&)> validator_;
};

}  // namespace vfo::bindings
