// One declaration per parameter. A module describes its config struct once, as a ParamTable: for every field its
// key, the member it fills, its range (numbers) or value names (enums) and a one-line doc. The default is the
// struct's own member initializer. From that one table come both the ParamSpecs the module declares (what
// `psl-harness params` lists and the grid loader checks) and the reading of a cell's ParamSet into the struct.
// Modes are enums named once by an EnumName array; a cell's string value is parsed once, when its config is read.
// How a module uses it, with an example: harness/README.md, section "Declaring parameters".
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "harness/api/params.h"

namespace harness {

// One value of an enum and the word grids use for it. A module lists them once, in the order `psl-harness params`
// shows them as choices:
//   inline constexpr harness::EnumName<Device> kDeviceNames[] = {{Device::kAuto, "auto"}, {Device::kCpu, "cpu"}};
template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

// The word for `value`; throws std::logic_error when `names` lacks it (a table that misses a value of its enum).
template <class E>
std::string_view NameOf(std::span<const EnumName<E>> names, E value) {
  for (const EnumName<E>& n : names)
    if (n.value == value) return n.name;
  throw std::logic_error("enum value " + std::to_string(static_cast<long long>(value)) + " has no name");
}
template <class E, std::size_t N>
std::string_view NameOf(const EnumName<E> (&names)[N], E value) {
  return NameOf(std::span<const EnumName<E>>(names), value);
}

// The value named `name`, or nothing.
template <class E>
std::optional<E> FindByName(std::span<const EnumName<E>> names, std::string_view name) {
  for (const EnumName<E>& n : names)
    if (n.name == name) return n.value;
  return std::nullopt;
}
template <class E, std::size_t N>
std::optional<E> FindByName(const EnumName<E> (&names)[N], std::string_view name) {
  return FindByName(std::span<const EnumName<E>>(names), name);
}

// The value named `name`; throws std::invalid_argument "KEY 'NAME' is unknown; valid: a, b" otherwise. `key` says
// where the word came from (a parameter key, a command-line flag).
template <class E>
E ParseByName(std::span<const EnumName<E>> names, std::string_view name, std::string_view key) {
  if (std::optional<E> v = FindByName(names, name)) return *v;
  std::string valid;
  for (const EnumName<E>& n : names) valid += (valid.empty() ? "" : ", ") + std::string(n.name);
  throw std::invalid_argument(std::string(key) + " '" + std::string(name) + "' is unknown; valid: " + valid);
}
template <class E, std::size_t N>
E ParseByName(const EnumName<E> (&names)[N], std::string_view name, std::string_view key) {
  return ParseByName(std::span<const EnumName<E>>(names), name, key);
}

// Every name, in order (the choices of the enum's ParamSpec).
template <class E>
std::vector<std::string> AllNames(std::span<const EnumName<E>> names) {
  std::vector<std::string> out;
  for (const EnumName<E>& n : names) out.emplace_back(n.name);
  return out;
}

// An int parameter's value as the member's integer type; throws std::logic_error when it does not fit.
template <class I>
I AsIntOf(const std::string& key, const ParamValue& value) {
  const int64_t i = AsInt(key, value);
  if (i < static_cast<int64_t>(std::numeric_limits<I>::min()) || i > static_cast<int64_t>(std::numeric_limits<I>::max()))
    throw std::logic_error("parameter '" + key + "' = " + std::to_string(i) + " does not fit its field");
  return static_cast<I>(i);
}

// A field's name and its member pointer in one (`"batch_size", &C::batch_size`), so that the last part of every key
// is the name of the member it fills (as Drake's DRAKE_NVP does for its Serialize visitors).
#define PSL_FIELD(Config, member) #member, &Config::member

// The description of one config struct. Build it once (a function-local static) with one call per field:
//   using C = DrQV2Config;
//   static const auto table = harness::ParamTable<C>("rl.")
//       .Int(PSL_FIELD(C, batch_size), 1, 65536, "transitions per update")
//       .Enum(PSL_FIELD(C, device), kDeviceNames, "torch device");
// Each call throws std::logic_error when the key or the member was declared already.
template <class Config>
class ParamTable {
 public:
  using Bound = std::optional<double>;  // inclusive; std::nullopt: unbounded

  // Keys are `prefix + field`: "rl." gives "rl.batch_size"; "" keeps the field name (budget keys).
  explicit ParamTable(std::string prefix) : prefix_(std::move(prefix)) {}

  ParamTable& Int(std::string field, int Config::*m, Bound min, Bound max, std::string doc) {
    return IntField(std::move(field), m, min, max, std::move(doc));
  }
  ParamTable& Int(std::string field, int64_t Config::*m, Bound min, Bound max, std::string doc) {
    return IntField(std::move(field), m, min, max, std::move(doc));
  }
  ParamTable& Float(std::string field, double Config::*m, Bound min, Bound max, std::string doc) {
    return Add(std::move(field), m, [m, min, max, doc](const std::string& key, const Config& d) {
      return FloatParam(key, d.*m, min, max, doc);
    }, [m](const Config& c) { return ParamValue(c.*m); },
       [m](const std::string& key, const ParamValue& v, Config& c) { c.*m = AsFloat(key, v); });
  }
  ParamTable& Bool(std::string field, bool Config::*m, std::string doc) {
    return Add(std::move(field), m, [m, doc](const std::string& key, const Config& d) {
      return BoolParam(key, d.*m, doc);
    }, [m](const Config& c) { return ParamValue(c.*m); },
       [m](const std::string& key, const ParamValue& v, Config& c) { c.*m = AsBool(key, v); });
  }
  // Any string (a path, a model name, a schedule formula). A mode is an Enum, not a String.
  ParamTable& String(std::string field, std::string Config::*m, std::string doc) {
    return Add(std::move(field), m, [m, doc](const std::string& key, const Config& d) {
      return StringParam(key, d.*m, doc);
    }, [m](const Config& c) { return ParamValue(c.*m); },
       [m](const std::string& key, const ParamValue& v, Config& c) { c.*m = AsString(key, v); });
  }
  // A string parameter whose choices are the names of `names`, read into the enum member.
  template <class E, std::size_t N>
  ParamTable& Enum(std::string field, E Config::*m, const EnumName<E> (&names)[N], std::string doc) {
    const std::span<const EnumName<E>> all(names);
    return Add(std::move(field), m, [m, all, doc](const std::string& key, const Config& d) {
      return ChoiceParam(key, std::string(NameOf(all, d.*m)), AllNames(all), doc);
    }, [m, all](const Config& c) { return ParamValue(std::string(NameOf(all, c.*m))); },
       [m, all](const std::string& key, const ParamValue& v, Config& c) { c.*m = ParseByName(all, AsString(key, v), key); });
  }

  // Marks the key declared last as added after cells were stored (ParamSpec::added_later): its default leaves
  // the ids of those cells as they were. Only for a key whose default keeps the behaviour the cells ran with.
  ParamTable& AddedLater() {
    if (rows_.empty()) throw std::logic_error("ParamTable: AddedLater() before any key (prefix '" + prefix_ + "')");
    rows_.back().added_later = true;
    return *this;
  }

  std::size_t size() const { return rows_.size(); }
  // Every key, in declaration order.
  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const Row& r : rows_) keys.push_back(r.key);
    return keys;
  }
  // The declarations, defaults taken from `defaults` (normally a default-constructed struct).
  std::vector<ParamSpec> Specs(const Config& defaults = Config{}) const {
    std::vector<ParamSpec> specs;
    for (const Row& r : rows_) {
      specs.push_back(r.spec(r.key, defaults));
      specs.back().added_later = r.added_later;
    }
    return specs;
  }
  // Every key of `params` into a struct; throws std::logic_error naming a missing or mistyped key and
  // std::invalid_argument for an enum word the table does not know.
  Config Read(const ParamSet& params) const {
    Config c{};
    for (const Row& r : rows_) r.set(r.key, params.Get(r.key), c);
    return c;
  }
  // One key: whether the table has it, its value in `config`, and setting it (`value` of the declared type).
  bool Has(const std::string& key) const { return FindRow(key) != nullptr; }
  ParamValue Get(const Config& config, const std::string& key) const { return RowOf(key).get(config); }
  void Set(const std::string& key, const ParamValue& value, Config* config) const {
    RowOf(key).set(key, value, *config);
  }
  // Every key with its value in `config` (Read of the result gives `config` back).
  ParamSet Values(const Config& config) const {
    ParamSet out;
    for (const Row& r : rows_) out.Set(r.key, r.get(config));
    return out;
  }

 private:
  struct Row {
    std::string key;
    std::size_t offset;  // of the member in Config, bytes: tells two declarations of one member apart
    std::function<ParamSpec(const std::string& key, const Config& defaults)> spec;
    std::function<ParamValue(const Config&)> get;
    std::function<void(const std::string& key, const ParamValue&, Config&)> set;
    bool added_later = false;
  };

  template <class I>
  ParamTable& IntField(std::string field, I Config::*m, Bound min, Bound max, std::string doc) {
    return Add(std::move(field), m, [m, min, max, doc](const std::string& key, const Config& d) {
      return IntParam(key, static_cast<int64_t>(d.*m), min, max, doc);
    }, [m](const Config& c) { return ParamValue(static_cast<int64_t>(c.*m)); },
       [m](const std::string& key, const ParamValue& v, Config& c) { c.*m = AsIntOf<I>(key, v); });
  }

  template <class M, class SpecFn, class GetFn, class SetFn>
  ParamTable& Add(std::string field, M Config::*m, SpecFn spec, GetFn get, SetFn set) {
    const Config probe{};
    const std::size_t offset = static_cast<std::size_t>(reinterpret_cast<const char*>(&(probe.*m)) -
                                                        reinterpret_cast<const char*>(&probe));
    std::string key = prefix_ + field;
    if (field.empty()) throw std::logic_error("ParamTable: a field name is empty (prefix '" + prefix_ + "')");
    for (const Row& r : rows_) {
      if (r.key == key) throw std::logic_error("ParamTable: parameter '" + key + "' is declared twice");
      if (r.offset == offset)
        throw std::logic_error("ParamTable: '" + key + "' and '" + r.key + "' fill the same member");
    }
    rows_.push_back({std::move(key), offset, std::move(spec), std::move(get), std::move(set), false});
    return *this;
  }

  const Row* FindRow(const std::string& key) const {
    for (const Row& r : rows_)
      if (r.key == key) return &r;
    return nullptr;
  }
  const Row& RowOf(const std::string& key) const {
    if (const Row* r = FindRow(key)) return *r;
    throw std::logic_error("ParamTable: '" + key + "' is not a key of this table (prefix '" + prefix_ + "')");
  }

  std::string prefix_;
  std::vector<Row> rows_;
};

// The number of fields of an aggregate struct (no base classes, no C arrays), found at compile time. Tests compare
// it with ParamTable::size() so that a field added to a config struct without a declaration is caught.
namespace detail {
struct AnyField {
  template <class T>
  operator T() const;  // declared only: used in unevaluated brace-initialization
};
template <class T, class... Fields>
constexpr std::size_t CountFields() {
  if constexpr (requires { T{Fields{}..., AnyField{}}; }) return CountFields<T, Fields..., AnyField>();
  else return sizeof...(Fields);
}
}  // namespace detail

template <class T>
constexpr std::size_t AggregateFieldCount() {
  return detail::CountFields<T>();
}

}  // namespace harness
