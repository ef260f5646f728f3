// The scene readers' toolkit (yaml_reader.hpp): typed reads, known-key maps, "did you mean".
#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <utility>

namespace torslip::input {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Edit distance counting a swap of neighbours as one edit (optimal string alignment),
// case-insensitive: `E` for `e`, `frction` for `friction` and `cvs` for `csv` are all near.
std::size_t edit_distance(const std::string& a0, const std::string& b0) {
  const std::string a = lower(a0), b = lower(b0);
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] =
          std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string item(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) s += (i ? ", " : "") + words[i];
  return s;
}

std::optional<std::string> nearest(const std::string& word, const std::vector<std::string>& known) {
  std::optional<std::string> best;
  std::size_t best_d = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(word, k);
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

std::string unknown_message(const std::string& what, const std::string& word,
                            const std::vector<std::string>& known) {
  std::string s = "unknown " + what + " '" + word + "'";
  if (auto near = nearest(word, known)) s += " (did you mean '" + *near + "'?)";
  return s + "; expected one of: " + join(known);
}

std::string describe(const Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
  }
  return "something else";
}

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);  // from_chars takes no '+'
    if (!s.empty() && s.front() == '-') return std::nullopt;
  }
  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - start;
  };
  std::size_t mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return std::nullopt;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return std::nullopt;
  }
  if (i != s.size()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Reader::Reader(std::string file, std::filesystem::path base_dir)
    : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

Mark Reader::mark(const Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.is_null()) return Mark{file_, 0, 0};
  return Mark{file_, m.line + 1, m.column + 1};
}

void Reader::fail(const Node& at, const std::string& key, const std::string& what) const {
  throw InputError(mark(at), key, what);
}

double Reader::number(const Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "expected a number, got " + describe(n));
  // A quoted scalar (tag "!") or one tagged !!str is text, even if it looks like a number.
  const std::string& tag = n.Tag();
  const bool numeric_tag = tag == "?" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:int";
  const auto v = numeric_tag ? parse_number(n.Scalar()) : std::nullopt;
  if (!v) {
    fail(n, key, "expected a number, got " + std::string(numeric_tag ? "" : "the text ") + describe(n));
  }
  return *v;
}

double Reader::positive(const Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v > 0.0)) fail(n, key, "must be > 0, got " + n.Scalar());
  return v;
}

int Reader::integer(const Node& n, const std::string& key, int lo, int hi) const {
  const double v = number(n, key);
  if (v != std::floor(v)) fail(n, key, "expected a whole number, got " + n.Scalar());
  if (v < lo || v > hi) {
    const bool open = hi == std::numeric_limits<int>::max();
    if (open && v > hi) fail(n, key, "is too large: " + n.Scalar());
    const std::string range =
        open ? ">= " + std::to_string(lo) : "between " + std::to_string(lo) + " and " + std::to_string(hi);
    fail(n, key, "must be " + range + ", got " + n.Scalar());
  }
  return static_cast<int>(v);
}

std::string Reader::text(const Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "expected text, got " + describe(n));
  return n.Scalar();
}

std::size_t Reader::word(const Node& n, const std::string& key, const std::string& what,
                         const std::vector<std::string>& words) const {
  if (!n.IsScalar()) fail(n, key, "expected one of " + join(words) + ", got " + describe(n));
  const auto it = std::find(words.begin(), words.end(), n.Scalar());
  if (it == words.end()) fail(n, key, unknown_message(what, n.Scalar(), words));
  return static_cast<std::size_t>(it - words.begin());
}

Eigen::Vector2d Reader::pair(const Node& n, const std::string& key) const {
  if (!n.IsSequence() || n.size() != 2) {
    std::string got = describe(n);
    if (n.IsSequence()) got = "a list of " + std::to_string(n.size());
    fail(n, key, "expected a pair [x, y] of numbers, got " + got);
  }
  return {number(n[0], item(key, 0)), number(n[1], item(key, 1))};
}

Node Reader::sequence(const Node& n, const std::string& key, const std::string& of) const {
  if (!n.IsSequence()) fail(n, key, "expected a list of " + of + ", got " + describe(n));
  if (n.size() == 0) fail(n, key, "the list of " + of + " is empty");
  return n;
}

Map::Map(const Reader& r, const Node& node, std::string path, std::vector<std::string> known,
         const std::string& noun)
    : r_(r), node_(node), path_(std::move(path)) {
  if (!node.IsMap()) {
    r.fail(node, path_, "expected a map with keys among " + join(known) + ", got " + describe(node));
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    // Copies: the iterator hands out a temporary pair of handles.
    const Node k = it->first, value = it->second;
    if (!k.IsScalar()) r.fail(k, path_, "a key must be a plain name, got " + describe(k));
    const std::string name = k.Scalar();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      r.fail(k, child(path_, name), unknown_message(noun, name, known));
    }
    if (has(name)) r.fail(k, child(path_, name), "the key '" + name + "' is given twice");
    // No key of a scene may be left empty; the mark of an empty value is wherever the parser
    // went next, so point at the key instead.
    if (value.IsNull()) r.fail(k, child(path_, name), "the key '" + name + "' has no value");
    entries_.push_back({name, k, value});
  }
}

std::optional<Node> Map::get(const std::string& key) const {
  if (const Entry* e = find(key)) return e->value;
  return std::nullopt;
}

Node Map::require(const std::string& key) const {
  if (const Entry* e = find(key)) return e->value;
  r_.fail(node_, path(key), "missing key '" + key + "'");
}

const Map::Entry* Map::find(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

std::size_t exactly_one(const Reader& r, const Map& m, const std::vector<std::string>& choices) {
  std::vector<std::size_t> present;
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (m.has(choices[i])) present.push_back(i);
  std::string options;
  for (std::size_t i = 0; i < choices.size(); ++i)
    options += (i == 0 ? "'" : i + 1 == choices.size() ? " or '" : ", '") + choices[i] + "'";
  if (present.empty()) r.fail(m.node(), m.path(), "missing key: give exactly one of " + options);
  if (present.size() > 1) {
    r.fail(m.key_node(choices[present[1]]), m.path(),
           "give exactly one of " + options + ", not '" + choices[present[0]] + "' and '" +
               choices[present[1]] + "'");
  }
  return present.front();
}

}  // namespace torslip::input
