// How a row of the scenario key table (scenario_keys.h) stores its key: a field of the
// struct its section reads into. The generic section reader (read_keys, yaml_reader.h)
// walks a section's rows, takes each key's value from the file or the row's default,
// checks the row's bound and words, and hands the value to the row's field, which converts
// it (units, a word to an enum) and stores it. A row without a field is read in context by
// its section's check function (the cross-key constraints its `constraint` states).
//
// The fields: field (a member, scaled for units), element (an entry of a vector), choice /
// choices (words to values; their words become the row's allowed words), range ([min, max]
// into two members), setter (a value landing in several fields), scenario_file (a file
// named relative to the scenario), section / same_section (a nested mapping).
//
// A new key is one row with its field; a new section a row with `section(&Parent::member)`
// (or same_section) and the rows of its keys, whose fields name the member's struct. A
// section whose struct needs the rest of the scenario first has a row without a field and
// is read by its check function with read_keys (motor, spatial: scenario.cc).
#pragma once

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <variant>
#include <vector>

namespace unthrottled {

class YamlReader;

/// A key's value as read: a number (an integer too; the word `none` of a key that accepts
/// it is +infinity), a boolean, a word, or a list; monostate when absent without a default.
using KeyValue = std::variant<std::monostate, double, bool, std::string, std::vector<double>,
                              std::vector<std::string>>;

/// Thrown by a field that cannot take a value (a file that does not open): the section
/// reader reports it as `FILE:LINE: key: message`.
struct KeyValueError {
  std::string message;
};

/// Where a row's key goes. Empty (no target): the key is read in context.
struct KeyField {
  /// The struct the row's section reads into.
  const std::type_info* target = nullptr;
  /// Value rows: converts and stores `value` into `*object` (a `target`); `reader` is the
  /// key's section (its file names the scenario).
  std::function<void(void* object, const KeyValue& value, const YamlReader& reader)> store;
  /// Section rows: the struct inside `*object` the section's keys read into (an optional
  /// is emplaced), of type `inner`.
  std::function<void*(void* object)> open;
  const std::type_info* inner = nullptr;
  /// Word fields: the words understood, in order; they become the row's allowed words.
  std::vector<std::string> words;

  explicit operator bool() const { return target != nullptr; }
};

namespace fields {

/// Where in S a field lies: a member, or a member of a member (`at(&S::a, &A::b)`).
template <class S, class M>
struct Place {
  std::function<M&(S&)> get;
};
template <class S, class M>
Place<S, M> at(M S::*member) {
  return {[member](S& s) -> M& { return s.*member; }};
}
template <class S, class A, class M>
Place<S, M> at(A S::*outer, M A::*member) {
  return {[outer, member](S& s) -> M& { return (s.*outer).*member; }};
}

/// A word and the value it stands for, in the order the table lists the words.
template <class V>
using WordMap = std::vector<std::pair<std::string, V>>;

namespace detail {

template <class T> struct IsOptional : std::false_type {};
template <class T> struct IsOptional<std::optional<T>> : std::true_type {};
template <class T> struct IsVector : std::false_type {};
template <int N> struct IsVector<Eigen::Matrix<double, N, 1>> : std::true_type {};
template <class T> inline constexpr bool kNoConversion = false;

/// A read value into a field of type T; numbers (each entry of a list) times `scale`.
template <class T>
void assign(T& to, const KeyValue& value, double scale) {
  if constexpr (std::is_same_v<T, double>) {
    to = std::get<double>(value) * scale;
  } else if constexpr (std::is_same_v<T, int>) {
    to = static_cast<int>(std::get<double>(value));
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    to = std::get<T>(value);
    for (double& x : to) x *= scale;
  } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string> ||
                       std::is_same_v<T, std::vector<std::string>>) {
    to = std::get<T>(value);
  } else if constexpr (IsOptional<T>::value) {
    typename T::value_type v{};
    assign(v, value, scale);
    to = v;
  } else if constexpr (IsVector<T>::value) {
    const auto& list = std::get<std::vector<double>>(value);
    if (list.size() != static_cast<std::size_t>(to.size()))
      throw std::logic_error("a key's list does not have its field's size");
    for (int i = 0; i < to.size(); ++i) to[i] = list[i] * scale;
  } else {
    static_assert(kNoConversion<T>, "no conversion from a key's value to this field type");
  }
}

template <class V>
const V& word_value(const WordMap<V>& map, const std::string& word) {
  for (const auto& [w, v] : map)
    if (w == word) return v;
  throw std::logic_error("scenario key: unhandled word " + word);
}

template <class V>
std::vector<std::string> words_of(const WordMap<V>& map) {
  std::vector<std::string> words;
  for (const auto& entry : map) words.push_back(entry.first);
  return words;
}

}  // namespace detail

/// The row's key stored by `store(S&, value, reader)`.
template <class S, class Store>
KeyField bound(Store store) {
  KeyField f;
  f.target = &typeid(S);
  f.store = [store](void* object, const KeyValue& value, const YamlReader& reader) {
    store(*static_cast<S*>(object), value, reader);
  };
  return f;
}

/// The field at `place`, numbers times `scale` (kDeg for a key in degrees).
template <class S, class M>
KeyField field(Place<S, M> place, double scale = 1.0) {
  return bound<S>([place, scale](S& s, const KeyValue& v, const YamlReader&) {
    detail::assign(place.get(s), v, scale);
  });
}
template <class S, class M>
KeyField field(M S::*member, double scale = 1.0) {
  return field(at(member), scale);
}

/// Entry `index` of the vector at `place`, times `scale`.
template <class S, class V>
KeyField element(Place<S, V> place, int index, double scale = 1.0) {
  return bound<S>([place, index, scale](S& s, const KeyValue& v, const YamlReader&) {
    place.get(s)[index] = std::get<double>(v) * scale;
  });
}
/// Entry `index` of the vector V the section reads into (a state's px .. q_deg_s).
template <class V>
KeyField element(int index, double scale = 1.0) {
  return element(Place<V, V>{[](V& x) -> V& { return x; }}, index, scale);
}

/// A value that lands in more than one field, or in part of one.
template <class S, class T>
KeyField setter(void (*set)(S&, const T&)) {
  return bound<S>([set](S& s, const KeyValue& v, const YamlReader&) {
    T value{};
    detail::assign(value, v, 1.0);
    set(s, value);
  });
}

/// A word (`map`'s words are the row's allowed words) stored as its value.
template <class S, class M, class V>
KeyField choice(Place<S, M> place, WordMap<V> map) {
  KeyField f = bound<S>([place, map](S& s, const KeyValue& v, const YamlReader&) {
    place.get(s) = detail::word_value(map, std::get<std::string>(v));
  });
  f.words = detail::words_of(map);
  return f;
}
template <class S, class M, class V>
KeyField choice(M S::*member, WordMap<V> map) {
  return choice(at(member), std::move(map));
}
/// A word whose value lands in more than one field.
template <class S, class V>
KeyField choice(void (*set)(S&, const V&), WordMap<V> map) {
  KeyField f = bound<S>([set, map](S& s, const KeyValue& v, const YamlReader&) {
    set(s, detail::word_value(map, std::get<std::string>(v)));
  });
  f.words = detail::words_of(map);
  return f;
}

/// A list of words stored as the list of their values.
template <class S, class V>
KeyField choices(std::vector<V> S::*member, WordMap<V> map) {
  KeyField f = bound<S>([member, map](S& s, const KeyValue& v, const YamlReader&) {
    std::vector<V> values;
    for (const std::string& w : std::get<std::vector<std::string>>(v))
      values.push_back(detail::word_value(map, w));
    s.*member = values;
  });
  f.words = detail::words_of(map);
  return f;
}

/// Two numbers [min, max] into two fields.
template <class S>
KeyField range(Place<S, double> lo, Place<S, double> hi) {
  return bound<S>([lo, hi](S& s, const KeyValue& v, const YamlReader&) {
    const auto& list = std::get<std::vector<double>>(v);
    lo.get(s) = list.at(0);
    hi.get(s) = list.at(1);
  });
}

/// A nested mapping whose keys read into the member at `place` of S (emplaced when it is an
/// optional, so its fields start at the struct's defaults).
template <class S, class M>
KeyField section(Place<S, M> place) {
  KeyField f;
  f.target = &typeid(S);
  if constexpr (detail::IsOptional<M>::value) {
    f.inner = &typeid(typename M::value_type);
    f.open = [place](void* object) -> void* { return &place.get(*static_cast<S*>(object)).emplace(); };
  } else {
    f.inner = &typeid(M);
    f.open = [place](void* object) -> void* { return &place.get(*static_cast<S*>(object)); };
  }
  return f;
}
template <class S, class M>
KeyField section(M S::*member) {
  return section(at(member));
}

/// A nested mapping whose keys read into the struct of its parent's section.
template <class S>
KeyField same_section() {
  KeyField f;
  f.target = &typeid(S);
  f.inner = &typeid(S);
  f.open = [](void* object) { return object; };
  return f;
}

/// The path `file` names relative to the folder of the scenario `scenario` (absolute paths
/// as they are); KeyValueError when it does not open.
std::string resolve_scenario_file(const std::string& file, const std::string& scenario);
/// The file of `reader`'s scenario (keeps YamlReader out of this header's templates).
const std::string& scenario_path(const YamlReader& reader);

/// A file named relative to the scenario's folder, stored as the path opened.
template <class S>
KeyField scenario_file(std::string S::*member) {
  return bound<S>([member](S& s, const KeyValue& v, const YamlReader& reader) {
    s.*member = resolve_scenario_file(std::get<std::string>(v), scenario_path(reader));
  });
}

}  // namespace fields
}  // namespace unthrottled
