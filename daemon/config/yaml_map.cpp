#include "daemon/config/yaml_map.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <utility>

#include "daemon/config/config_error.hpp"

namespace lrodom::daemon {

bool Range::contains(double v) const noexcept {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return std::isfinite(v) && lo_ok && hi_ok;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  std::string s;
  if (has_lo && has_hi && !lo_open && !hi_open) {
    s = format_number(lo) + ".." + format_number(hi);
  } else if (has_lo && has_hi) {
    s = format_number(lo) + (lo_open ? " < " : " <= ") + "value" + (hi_open ? " < " : " <= ") +
        format_number(hi);
  } else if (has_lo) {
    s = (lo_open ? "> " : ">= ") + format_number(lo);
  } else if (has_hi) {
    s = (hi_open ? "< " : "<= ") + format_number(hi);
  } else {
    s = "any finite number";
  }
  if (*unit != '\0') s += std::string(" ") + unit;
  return s;
}

Range at_least(double lo, const char* unit) { return Range{lo, Range{}.hi, false, false, unit}; }
Range above(double lo, const char* unit) { return Range{lo, Range{}.hi, true, false, unit}; }
Range between(double lo, double hi, const char* unit) { return Range{lo, hi, false, false, unit}; }

std::string format_number(double v) {
  std::array<char, 64> buf{};
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), result.ptr);
}

std::optional<double> parse_number(const std::string& text) {
  // from_chars rejects a leading '+', which YAML writers produce; accept it.
  const std::size_t skip = !text.empty() && text[0] == '+' ? 1 : 0;
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data() + skip, end, v);
  if (ec != std::errc() || ptr != end || skip == text.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::optional<std::uint64_t> parse_unsigned(const std::string& text) {
  const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  const char* begin = text.data() + (hex ? 2 : 0);
  const char* end = text.data() + text.size();
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, v, hex ? 16 : 10);
  if (ec != std::errc() || ptr != end || begin == end) return std::nullopt;
  return v;
}

std::string yaml_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  // A parsed node keeps the style it was written in, and the emitter follows it: set flow on a copy.
  YAML::Node copy = YAML::Clone(node);
  copy.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Emitter out;
  out << copy;
  return out.c_str();
}

namespace {

std::string join(const std::vector<std::string_view>& items) {
  std::string s;
  for (std::string_view item : items) {
    if (!s.empty()) s += ", ";
    s += item;
  }
  return s;
}

std::string sizes_text(const std::vector<std::size_t>& sizes) {
  std::string s;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (i > 0) s += i + 1 == sizes.size() ? " or " : ", ";
    s += std::to_string(sizes[i]);
  }
  return s;
}

}  // namespace

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_.IsNull()) node_ = YAML::Node(YAML::NodeType::Map);
  if (!node_.IsMap()) {
    fail(path_.empty() ? "(top level)" : path_, yaml_text(node_) + " is not a map of keys");
  }
}

std::string YamlMap::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void YamlMap::fail(const std::string& key_path, const std::string& message) const {
  throw ConfigError(file_ + ": " + key_path + ": " + message);
}

bool YamlMap::has(std::string_view key) const {
  const YAML::Node& cnode = node_;  // const access does not insert the key
  return static_cast<bool>(cnode[std::string(key)]);
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> names;
  for (const auto& entry : node_) names.push_back(entry.first.as<std::string>());
  return names;
}

std::optional<YAML::Node> YamlMap::find(std::string_view key) {
  known_.emplace(key);
  if (!has(key)) return std::nullopt;
  return node_[std::string(key)];
}

void YamlMap::set(std::string_view key, const std::string& value) {
  known_.emplace(key);
  node_[std::string(key)] = value;
}

YAML::Node YamlMap::scalar(std::string_view key, const std::optional<std::string>& fallback) {
  std::optional<YAML::Node> node = find(key);
  if (!node) {
    if (!fallback) fail(path_of(key), "is missing (required)");
    set(key, *fallback);
    return node_[std::string(key)];
  }
  if (!node->IsScalar()) fail(path_of(key), yaml_text(*node) + " is not a single value");
  return *node;
}

double YamlMap::number(std::string_view key, double fallback, const Range& range) {
  const YAML::Node node = scalar(key, format_number(fallback));
  const std::optional<double> v = parse_number(node.Scalar());
  if (!v) fail(path_of(key), node.Scalar() + " is not a number (" + range.describe() + ")");
  if (!range.contains(*v))
    fail(path_of(key), node.Scalar() + " is not allowed (" + range.describe() + ")");
  return *v;
}

double YamlMap::number(std::string_view key, const Range& range) {
  const YAML::Node node = scalar(key, std::nullopt);
  const std::optional<double> v = parse_number(node.Scalar());
  if (!v || !range.contains(*v)) {
    fail(path_of(key), node.Scalar() + " is not allowed (" + range.describe() + ")");
  }
  return *v;
}

std::optional<double> YamlMap::optional_number(std::string_view key, const Range& range) {
  if (!has(key)) {
    known_.emplace(key);
    return std::nullopt;
  }
  return number(key, range);
}

std::uint64_t YamlMap::integer(std::string_view key, std::uint64_t fallback, std::uint64_t lo,
                               std::uint64_t hi, bool hex) {
  std::string fallback_text = std::to_string(fallback);
  if (hex) {
    std::array<char, 24> buf{};
    const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), fallback, 16);
    fallback_text = "0x" + std::string(buf.data(), result.ptr);
  }
  const YAML::Node node = scalar(key, fallback_text);
  const std::optional<std::uint64_t> v = parse_unsigned(node.Scalar());
  if (!v || *v < lo || *v > hi) {
    fail(path_of(key), node.Scalar() + " is not allowed (an integer " + std::to_string(lo) + ".." +
                           std::to_string(hi) + ", decimal or 0x hex)");
  }
  return *v;
}

bool YamlMap::boolean(std::string_view key, bool fallback) {
  const YAML::Node node = scalar(key, fallback ? "true" : "false");
  if (node.Scalar() == "true") return true;
  if (node.Scalar() == "false") return false;
  fail(path_of(key), node.Scalar() + " is not allowed (true or false)");
}

std::string YamlMap::text(std::string_view key, std::string_view fallback) {
  return scalar(key, std::string(fallback)).Scalar();
}

std::size_t YamlMap::choice(std::string_view key, std::size_t fallback,
                            const std::vector<std::string_view>& choices) {
  const std::string value = scalar(key, std::string(choices.at(fallback))).Scalar();
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i] == value) return i;
  }
  fail(path_of(key), value + " is not allowed (" + join(choices) + ")");
}

std::vector<double> read_numbers(const YamlMap& owner, YAML::Node node, const std::string& path,
                                 const std::vector<std::size_t>& sizes, const Range& range,
                                 const char* what) {
  const std::string allowed =
      std::string(what) + " (" + sizes_text(sizes) + " numbers, each " + range.describe() + ")";
  bool ok = node.IsSequence();
  bool size_ok = false;
  for (std::size_t n : sizes) size_ok = size_ok || (ok && node.size() == n);
  ok = ok && size_ok;
  std::vector<double> values;
  for (std::size_t i = 0; ok && i < node.size(); ++i) {
    const std::optional<double> v =
        node[i].IsScalar() ? parse_number(node[i].Scalar()) : std::nullopt;
    ok = v && range.contains(*v);
    if (ok) values.push_back(*v);
  }
  if (!ok) owner.fail(path, yaml_text(node) + " is not " + allowed);
  node.SetStyle(YAML::EmitterStyle::Flow);
  return values;
}

std::vector<double> YamlMap::numbers(std::string_view key, const std::vector<double>& fallback,
                                     const std::vector<std::size_t>& sizes, const Range& range,
                                     const char* what) {
  if (!find(key)) {
    if (fallback.empty()) fail(path_of(key), "is missing (required)");
    YAML::Node list(YAML::NodeType::Sequence);
    for (double v : fallback) list.push_back(format_number(v));
    node_[std::string(key)] = list;
  }
  return read_numbers(*this, node_[std::string(key)], path_of(key), sizes, range, what);
}

std::optional<std::vector<double>> YamlMap::optional_numbers(std::string_view key,
                                                             const std::vector<std::size_t>& sizes,
                                                             const Range& range, const char* what) {
  if (!find(key)) return std::nullopt;
  return read_numbers(*this, node_[std::string(key)], path_of(key), sizes, range, what);
}

YamlMap YamlMap::map(std::string_view key) {
  if (!find(key)) node_[std::string(key)] = YAML::Node(YAML::NodeType::Map);
  YAML::Node child = node_[std::string(key)];
  if (child.IsNull()) {
    node_[std::string(key)] = YAML::Node(YAML::NodeType::Map);
    child = node_[std::string(key)];
  }
  return YamlMap(child, file_, path_of(key));
}

YAML::Node YamlMap::sequence(std::string_view key) {
  if (!find(key)) node_[std::string(key)] = YAML::Node(YAML::NodeType::Sequence);
  YAML::Node list = node_[std::string(key)];
  if (!list.IsSequence()) fail(path_of(key), yaml_text(list) + " is not a list");
  // An empty block-style list is emitted as "key:\n  []"; flow style keeps it "key: []", the
  // same text as it reads back.
  if (list.size() == 0) list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

std::vector<YamlMap> YamlMap::maps(std::string_view key) {
  YAML::Node list = sequence(key);
  std::vector<YamlMap> items;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item_path = path_of(key) + "[" + std::to_string(i) + "]";
    if (!list[i].IsMap()) fail(item_path, yaml_text(list[i]) + " is not a map of keys");
    items.emplace_back(list[i], file_, item_path);
  }
  return items;
}

void YamlMap::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (!known_.contains(key)) {
      std::vector<std::string_view> names(known_.begin(), known_.end());
      fail(path_of(key), "unknown key (allowed here: " + join(names) + ")");
    }
  }
}

}  // namespace lrodom::daemon
