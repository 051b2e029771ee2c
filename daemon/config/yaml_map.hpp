#pragma once
// Reading one YAML map (of lrodomd.yaml, or of a scenario) with the checks the project's config
// rules ask for: every value is parsed strictly and range-checked, an error (ConfigError) names
// the file, the key path, the bad value and what is allowed, and finish() rejects the keys
// nobody asked for.
//
// A key that is absent gets its default written into the node, so that the document, emitted
// after loading, is the fully resolved configuration with every key the loader knows. Defaults are
// written as the shortest text that reads back to the same number, which keeps that text
// deterministic and loading it again a fixed point.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/enum_name.hpp"

namespace lrodom::daemon {

// The allowed values of a number: lo .. hi, either end open or unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  const char* unit = "";

  bool contains(double v) const noexcept;
  std::string describe() const;  // "0 < value <= 1000 Hz", "0..255", ">= 0 m"
};

// Common ranges.
Range at_least(double lo, const char* unit = "");
Range above(double lo, const char* unit = "");
Range between(double lo, double hi, const char* unit = "");

// The text of a node as it appears in messages: scalars as written, sequences and maps in flow
// style ("[-1, 2, 3]").
std::string yaml_text(const YAML::Node& node);

class YamlMap {
 public:
  // `node` is a map, or null for an empty one (which then becomes a map, to take the defaults).
  // `file` prefixes every message; `path` is the key path of this map ("world.ground", "" at
  // the top).
  YamlMap(YAML::Node node, std::string file, std::string path);

  double number(std::string_view key, double fallback, const Range& range);
  double number(std::string_view key, const Range& range);  // required
  std::optional<double> optional_number(std::string_view key, const Range& range);
  // Integers accept decimal or 0x-prefixed hex; a written default is hex when `hex` is set.
  std::uint64_t integer(std::string_view key, std::uint64_t fallback, std::uint64_t lo,
                        std::uint64_t hi, bool hex = false);
  bool boolean(std::string_view key, bool fallback);
  std::string text(std::string_view key, std::string_view fallback);
  // One of `choices`, returned as its index.
  std::size_t choice(std::string_view key, std::size_t fallback,
                     const std::vector<std::string_view>& choices);
  // One of an enum's configuration names (core::EnumName tables, kept next to each enum).
  template <typename E, std::size_t N>
  E enumeration(std::string_view key, E fallback, const std::array<core::EnumName<E>, N>& names) {
    std::vector<std::string_view> choices;
    std::size_t fallback_index = 0;
    for (std::size_t i = 0; i < N; ++i) {
      choices.push_back(names[i].name);
      if (names[i].value == fallback) fallback_index = i;
    }
    return names[choice(key, fallback_index, choices)].value;
  }
  // A list of numbers whose length is one of `sizes`, each in `range`; `what` names it in the
  // message ("a size"). An empty fallback makes the key required.
  std::vector<double> numbers(std::string_view key, const std::vector<double>& fallback,
                              const std::vector<std::size_t>& sizes, const Range& range,
                              const char* what = "a vector");
  std::optional<std::vector<double>> optional_numbers(std::string_view key,
                                                      const std::vector<std::size_t>& sizes,
                                                      const Range& range,
                                                      const char* what = "a vector");

  // A nested map; created empty when absent so that its defaults appear.
  YamlMap map(std::string_view key);
  // A list of maps; an absent list is written as an empty one.
  std::vector<YamlMap> maps(std::string_view key);
  // The raw node of a list for callers that read other element types; written empty when
  // absent. Its elements' paths are path_of(key) + "[i]".
  YAML::Node sequence(std::string_view key);

  bool has(std::string_view key) const;
  // The keys present, in document order (for maps keyed by name, such as materials).
  std::vector<std::string> keys() const;
  // Writes a value (the loader's seed and duration), replacing what was there.
  void set(std::string_view key, const std::string& value);

  // Throws for the first key that none of the reads above asked for.
  void finish() const;

  std::string path_of(std::string_view key) const;
  [[noreturn]] void fail(const std::string& key_path, const std::string& message) const;
  const std::string& path() const noexcept { return path_; }

 private:
  std::optional<YAML::Node> find(std::string_view key);
  YAML::Node scalar(std::string_view key, const std::optional<std::string>& fallback);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string, std::less<>> known_;
};

// Shortest decimal text that parses back to v.
std::string format_number(double v);

// Strict parses of one scalar's text; nullopt if it is not entirely a number.
std::optional<double> parse_number(const std::string& text);
std::optional<std::uint64_t> parse_unsigned(const std::string& text);

// A list of numbers at `path` (used for lists of points): throws via `owner` when it is not a
// sequence of one of `sizes` numbers in `range`. Sets flow style on it.
std::vector<double> read_numbers(const YamlMap& owner, YAML::Node node, const std::string& path,
                                 const std::vector<std::size_t>& sizes, const Range& range,
                                 const char* what);

}  // namespace lrodom::daemon
