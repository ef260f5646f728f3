// The scene file: every key read and checked here, once. Errors name file:line:column (1-based,
// from yaml-cpp's 0-based marks) and the dotted key path, e.g. `history.segments[2].cycle.steps`.
#include "torslip/input/scene.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace torslip {
namespace {

namespace fs = std::filesystem;
using YAML::Node;

// The words of solver.method, in the order of enum Method.
const char* const method_names[] = {"auto", "cone", "paper-lp", "paper-nlp", "axisym"};

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) s += (i ? ", " : "") + words[i];
  return s;
}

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
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// The known word closest to `word`, if close enough to be a likely typo.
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

// A decimal number as written by hand: [+-]digits[.digits][(e|E)[+-]digits], finite.
// Hexadecimal, inf, nan and YAML 1.1 forms like 1_000 are refused rather than guessed at.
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

// Reads one scene document; knows the file's name (for marks) and folder (for history files).
class Reader {
 public:
  Reader(std::string file, fs::path base_dir)
      : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  const std::string& file() const { return file_; }
  const fs::path& base_dir() const { return base_dir_; }

  Mark mark(const Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.is_null()) return Mark{file_, 0, 0};
    return Mark{file_, m.line + 1, m.column + 1};
  }

  [[noreturn]] void fail(const Node& at, const std::string& key, const std::string& what) const {
    throw InputError(mark(at), key, what);
  }

  double number(const Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a number, got " + describe(n));
    // A quoted scalar (tag "!") or one tagged !!str is text, even if it looks like a number.
    const std::string& tag = n.Tag();
    const bool numeric_tag =
        tag == "?" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:int";
    const auto v = numeric_tag ? parse_number(n.Scalar()) : std::nullopt;
    if (!v) {
      fail(n, key,
           "expected a number, got " + std::string(numeric_tag ? "" : "the text ") + describe(n));
    }
    return *v;
  }

  double positive(const Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0.0)) fail(n, key, "must be > 0, got " + n.Scalar());
    return v;
  }

  // Integer keys take a whole number; 30, 3.0e1 and 30.0 all mean 30, 2.5 is refused.
  int integer(const Node& n, const std::string& key, int lo, int hi) const {
    const double v = number(n, key);
    if (v != std::floor(v)) fail(n, key, "expected a whole number, got " + n.Scalar());
    if (v < lo || v > hi) {
      const bool open = hi == std::numeric_limits<int>::max();
      if (open && v > hi) fail(n, key, "is too large: " + n.Scalar());
      const std::string range =
          open ? ">= " + std::to_string(lo)
               : "between " + std::to_string(lo) + " and " + std::to_string(hi);
      fail(n, key, "must be " + range + ", got " + n.Scalar());
    }
    return static_cast<int>(v);
  }

  std::string text(const Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected text, got " + describe(n));
    return n.Scalar();
  }

  // One of a fixed set of words, e.g. a shape or a solver method.
  std::size_t word(const Node& n, const std::string& key, const std::string& what,
                   const std::vector<std::string>& words) const {
    if (!n.IsScalar()) fail(n, key, "expected one of " + join(words) + ", got " + describe(n));
    const auto it = std::find(words.begin(), words.end(), n.Scalar());
    if (it == words.end()) fail(n, key, unknown_message(what, n.Scalar(), words));
    return static_cast<std::size_t>(it - words.begin());
  }

  Eigen::Vector2d pair(const Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 2) {
      std::string got = describe(n);
      if (n.IsSequence()) got = "a list of " + std::to_string(n.size());
      fail(n, key, "expected a pair [x, y] of numbers, got " + got);
    }
    return {number(n[0], item(key, 0)), number(n[1], item(key, 1))};
  }

  Node sequence(const Node& n, const std::string& key, const std::string& of) const {
    if (!n.IsSequence()) fail(n, key, "expected a list of " + of + ", got " + describe(n));
    if (n.size() == 0) fail(n, key, "the list of " + of + " is empty");
    return n;
  }

 private:
  std::string file_;
  fs::path base_dir_;
};

// A map whose keys are all known: unknown or repeated keys are refused when it is made.
class Map {
 public:
  Map(const Reader& r, const Node& node, std::string path, std::vector<std::string> known,
      const std::string& noun = "key")
      : r_(r), node_(node), path_(std::move(path)) {
    if (!node.IsMap()) {
      r.fail(node, path_,
             "expected a map with keys among " + join(known) + ", got " + describe(node));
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

  const Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  std::string path(const std::string& key) const { return child(path_, key); }
  std::size_t size() const { return entries_.size(); }
  const std::string& key_at(std::size_t i) const { return entries_[i].key; }
  const Node& key_node_at(std::size_t i) const { return entries_[i].key_node; }

  bool has(const std::string& key) const { return find(key) != nullptr; }

  std::optional<Node> get(const std::string& key) const {
    if (const Entry* e = find(key)) return e->value;
    return std::nullopt;
  }

  const Node& key_node(const std::string& key) const { return find(key)->key_node; }

  Node require(const std::string& key) const {
    if (const Entry* e = find(key)) return e->value;
    r_.fail(node_, path(key), "missing key '" + key + "'");
  }

  // Reading helpers for the common cases.
  double number(const std::string& key) const { return r_.number(require(key), path(key)); }
  double positive(const std::string& key) const { return r_.positive(require(key), path(key)); }
  int integer(const std::string& key, int lo, int hi = std::numeric_limits<int>::max()) const {
    return r_.integer(require(key), path(key), lo, hi);
  }
  double number_or(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }

 private:
  struct Entry {
    std::string key;
    Node key_node, value;
  };
  const Entry* find(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }

  const Reader& r_;
  Node node_;
  std::string path_;
  std::vector<Entry> entries_;
};

// Exactly one of `choices` present in `m`; returns its index.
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

// ---------------------------------------------------------------------------------------------
// bodies

BodyConfig read_body(const Reader& r, const Node& n, const std::string& path) {
  BodyConfig b;
  b.mark = r.mark(n);
  if (n.IsScalar()) {
    if (n.Scalar() == "rigid") {
      b.rigid = true;
      return b;
    }
    std::string msg = "expected {E: ..., nu: ...} or the word 'rigid', got " + describe(n);
    if (nearest(n.Scalar(), {"rigid"})) msg += " (did you mean 'rigid'?)";
    r.fail(n, path, msg);
  }
  if (!n.IsMap())
    r.fail(n, path, "expected {E: ..., nu: ...} or the word 'rigid', got " + describe(n));
  const Map m(r, n, path, {"E", "nu"});
  b.E = m.positive("E");
  const Node nu = m.require("nu");
  b.nu = r.number(nu, m.path("nu"));
  if (!(b.nu > -1.0 && b.nu <= 0.5)) {
    r.fail(nu, m.path("nu"), "Poisson's ratio must satisfy -1 < nu <= 0.5, got " + nu.Scalar());
  }
  return b;
}

void read_bodies(const Reader& r, const Node& n, SceneConfig& scene) {
  const std::string path = "bodies";
  if (!n.IsSequence()) r.fail(n, path, "expected a list of two bodies, got " + describe(n));
  if (n.size() != 2) {
    r.fail(n, path, "expected exactly two bodies, got " + std::to_string(n.size()));
  }
  scene.body1 = read_body(r, n[0], item(path, 0));
  scene.body2 = read_body(r, n[1], item(path, 1));
  if (scene.body1.rigid) {
    r.fail(n[0], item(path, 0),
           "the first body must be elastic ({E: ..., nu: ...}); only the second may be rigid");
  }
}

// ---------------------------------------------------------------------------------------------
// contact

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// c lies on the closed segment ab, given that the three are collinear.
bool within(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

// Closed segments pq and uv share at least one point.
bool segments_meet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& u,
                   const Eigen::Vector2d& v) {
  const double d1 = cross(u, v, p), d2 = cross(u, v, q);
  const double d3 = cross(p, q, u), d4 = cross(p, q, v);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && within(u, v, p)) || (d2 == 0 && within(u, v, q)) ||
         (d3 == 0 && within(p, q, u)) || (d4 == 0 && within(p, q, v));
}

// A simple polygon of non-zero area: the grid builder integrates the pressure over its inside,
// which is ill-defined for a polygon that crosses itself.
void check_polygon(const Reader& r, const Node& list, const std::string& key,
                   const std::vector<Eigen::Vector2d>& v) {
  const std::size_t n = v.size();
  const auto edge = [&](std::size_t i) {
    return "edge " + std::to_string(i) + "-" + std::to_string((i + 1) % n);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] == v[(i + 1) % n]) {
      r.fail(list[(i + 1) % n], item(key, (i + 1) % n),
             "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                 " coincide (the polygon closes by itself: do not repeat the first vertex)");
    }
  }
  // All vertices on one line (the fan from vertex 0 spans no area): say so before the edges
  // are found to overlap.
  double fan = 0.0, extent = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    extent = std::max(extent, (v[i] - v[0]).cwiseAbs().maxCoeff());
    if (i + 1 < n) fan += std::abs(cross(v[0], v[i], v[i + 1]));
  }
  if (fan <= 1e-12 * extent * extent) r.fail(list, key, "the polygon has zero area");
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector2d &p = v[i], &q = v[(i + 1) % n], &u = v[j], &w = v[(j + 1) % n];
      if (j == i + 1 || (i == 0 && j == n - 1)) {
        // Neighbouring edges share one vertex; they may only meet there, so they must not fold
        // back onto each other.
        const Eigen::Vector2d& s = (j == i + 1) ? q : p;
        const Eigen::Vector2d& a = (j == i + 1) ? p : q;
        const Eigen::Vector2d& b = (j == i + 1) ? w : u;
        if (cross(s, a, b) == 0.0 && (a - s).dot(b - s) > 0.0) {
          r.fail(list, key,
                 edge(i) + " and " + edge(j) + " overlap: the polygon must not intersect itself");
        }
      } else if (segments_meet(p, q, u, w)) {
        r.fail(list, key,
               edge(i) + " and " + edge(j) + " meet: the polygon must not intersect itself");
      }
    }
  }
}

PressureConfig read_pressure(const Reader& r, const Node& n, const std::string& path, Shape shape,
                             const std::string& shape_name) {
  const Map m(r, n, path, {"uniform", "hertz"});
  PressureConfig p;
  if (exactly_one(r, m, {"uniform", "hertz"}) == 0) {
    p.kind = PressureConfig::Kind::uniform;
    p.value = m.positive("uniform");
  } else {
    if (shape != Shape::circle && shape != Shape::ellipse) {
      r.fail(m.key_node("hertz"), m.path("hertz"),
             "a Hertz pressure needs a circle or an ellipse, not a " + shape_name);
    }
    const Map h(r, m.require("hertz"), m.path("hertz"), {"p0"});
    p.kind = PressureConfig::Kind::hertz;
    p.value = h.positive("p0");
  }
  return p;
}

RegionConfig read_region(const Reader& r, const Node& n, const std::string& path) {
  const std::vector<std::string> shapes = {"circle", "ellipse", "rectangle", "polygon"};
  const Map m(r, n, path,
              {"shape", "center", "radius", "semi_axes", "size", "angle", "vertices", "pressure",
               "friction"});
  RegionConfig g;
  g.mark = r.mark(n);
  const std::size_t s = r.word(m.require("shape"), m.path("shape"), "shape", shapes);
  g.shape = static_cast<Shape>(s);
  const std::string& name = shapes[s];

  // The geometric keys each shape takes; the first one is required.
  static const std::vector<std::vector<std::string>> geometry = {{"radius", "center"},
                                                                 {"semi_axes", "center", "angle"},
                                                                 {"size", "center", "angle"},
                                                                 {"vertices"}};
  const auto& own = geometry[s];
  for (std::size_t i = 0; i < m.size(); ++i) {
    const std::string& k = m.key_at(i);
    if (k == "shape" || k == "pressure" || k == "friction") continue;
    if (std::find(own.begin(), own.end(), k) == own.end()) {
      r.fail(m.key_node_at(i), m.path(k),
             "'" + k + "' does not apply to a " + name + "; a " + name + " takes " + join(own));
    }
  }

  if (m.has("center")) g.center = r.pair(*m.get("center"), m.path("center"));
  g.angle = m.number_or("angle", 0.0);
  switch (g.shape) {
    case Shape::circle:
      g.radius = m.positive("radius");
      break;
    case Shape::ellipse:
    case Shape::rectangle: {
      const std::string key = g.shape == Shape::ellipse ? "semi_axes" : "size";
      const Node node = m.require(key);
      const Eigen::Vector2d v = r.pair(node, m.path(key));
      for (int i = 0; i < 2; ++i) {
        if (!(v[i] > 0.0))
          r.fail(node[i], item(m.path(key), i), "must be > 0, got " + node[i].Scalar());
      }
      (g.shape == Shape::ellipse ? g.semi_axes : g.size) = v;
      break;
    }
    case Shape::polygon: {
      const Node list = m.require("vertices");
      const std::string key = m.path("vertices");
      r.sequence(list, key, "vertices [x, y]");
      if (list.size() < 3) {
        r.fail(list, key,
               "a polygon needs at least 3 vertices, got " + std::to_string(list.size()));
      }
      for (std::size_t i = 0; i < list.size(); ++i)
        g.vertices.push_back(r.pair(list[i], item(key, i)));
      check_polygon(r, list, key, g.vertices);
      break;
    }
  }
  g.pressure = read_pressure(r, m.require("pressure"), m.path("pressure"), g.shape, name);
  if (m.has("friction")) g.friction = m.positive("friction");
  return g;
}

void read_contact(const Reader& r, const Node& n, SceneConfig& scene) {
  const Map m(r, n, "contact", {"hertz", "regions"});
  if (exactly_one(r, m, {"hertz", "regions"}) == 0) {
    const Node hn = m.require("hertz");
    const Map h(r, hn, m.path("hertz"), {"R1", "R2", "P"});
    HertzConfig hz;
    hz.mark = r.mark(hn);
    hz.R1 = h.positive("R1");
    hz.R2 = h.has("R2") ? h.positive("R2") : std::numeric_limits<double>::infinity();
    hz.P = h.positive("P");
    scene.contact.hertz = hz;
  } else {
    const std::string key = m.path("regions");
    const Node list = r.sequence(m.require("regions"), key, "regions");
    for (std::size_t i = 0; i < list.size(); ++i)
      scene.contact.regions.push_back(read_region(r, list[i], item(key, i)));
  }
}

// ---------------------------------------------------------------------------------------------
// grid

void read_grid(const Reader& r, const Node& n, GridConfig& grid) {
  const Map m(r, n, "grid", {"n", "h"});
  grid.mark = r.mark(n);
  if (exactly_one(r, m, {"n", "h"}) == 0) {
    grid.n = m.integer("n", 2, max_grid_n);
  } else {
    grid.h = m.positive("h");
  }
}

// ---------------------------------------------------------------------------------------------
// history

// A history file: one number per line (blank lines and lines starting with # skipped), or a CSV
// whose header row names a column `value`.
std::vector<double> read_history_file(const Reader& r, const Node& path_node,
                                      const std::string& key, const std::string& written) {
  fs::path file = written;
  if (file.is_relative()) file = (r.base_dir() / file).lexically_normal();
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    r.fail(path_node, key,
           fs::exists(file, ec) ? "the history file '" + name + "' is not a regular file"
                                : "the history file '" + name + "' does not exist");
  }
  std::ifstream in(file);
  if (!in) r.fail(path_node, key, "cannot read the history file '" + name + "'");

  const auto bad = [&](int line, int column, const std::string& what) {
    throw InputError(Mark{name, line, column}, "value", what);
  };

  std::vector<double> values;
  enum class Format { unknown, plain, csv } format = Format::unknown;
  std::size_t value_column = 0;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    const int first_column = static_cast<int>(content.data() - line.data()) + 1;

    if (format == Format::unknown) {
      if (parse_number(content)) {
        format = Format::plain;
      } else {
        // Not a number: it has to be a CSV header naming the `value` column.
        std::size_t column = 0, start = 0;
        bool found = false;
        while (true) {
          const std::size_t comma = line.find(',', start);
          std::string_view field = trim(std::string_view(line).substr(
              start, comma == std::string::npos ? std::string::npos : comma - start));
          if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
            field = field.substr(1, field.size() - 2);
          if (field == "value") {
            value_column = column;
            found = true;
            break;
          }
          if (comma == std::string::npos) break;
          start = comma + 1;
          ++column;
        }
        if (!found) {
          bad(lineno, first_column,
              "expected a number, or a CSV header with a column named 'value'; got '" +
                  std::string(content) + "'");
        }
        format = Format::csv;
        continue;
      }
    }

    if (format == Format::plain) {
      const auto v = parse_number(content);
      if (!v)
        bad(lineno, first_column,
            "expected one number per line, got '" + std::string(content) + "'");
      values.push_back(*v);
      continue;
    }

    // CSV row: pick the `value` field.
    std::size_t start = 0;
    for (std::size_t c = 0; c < value_column; ++c) {
      const std::size_t comma = line.find(',', start);
      if (comma == std::string::npos) {
        bad(lineno, first_column,
            "the row has " + std::to_string(c + 1) + " column(s); 'value' is column " +
                std::to_string(value_column + 1));
      }
      start = comma + 1;
    }
    const std::size_t comma = line.find(',', start);
    const std::string_view raw = std::string_view(line).substr(
        start, comma == std::string::npos ? std::string::npos : comma - start);
    std::string_view field = trim(raw);
    const int column = static_cast<int>(start + (raw.empty() ? 0 : field.data() - raw.data())) + 1;
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
      field = field.substr(1, field.size() - 2);
    const auto v = parse_number(field);
    if (!v) bad(lineno, column, "expected a number, got '" + std::string(field) + "'");
    values.push_back(*v);
  }
  if (in.bad()) r.fail(path_node, key, "error while reading the history file '" + name + "'");
  if (values.empty()) r.fail(path_node, key, "the history file '" + name + "' holds no values");
  return values;
}

std::vector<SegmentConfig> read_segments(const Reader& r, const Node& n, const std::string& key);

SegmentConfig read_segment(const Reader& r, const Node& n, const std::string& path) {
  const std::vector<std::string> kinds = {"ramp", "hold", "cycle", "table", "file", "repeat"};
  if (!n.IsMap()) {
    r.fail(n, path,
           "expected a map with one key, the segment's kind (" + join(kinds) + "), got " +
               describe(n));
  }
  const Map e(r, n, path, kinds, "segment kind");
  if (e.size() == 0) r.fail(n, path, "empty segment; give one of " + join(kinds));
  if (e.size() > 1) {
    r.fail(e.key_node_at(1), e.path(e.key_at(1)),
           "a segment has one kind, found '" + e.key_at(0) + "' and '" + e.key_at(1) +
               "' (start each segment with its own '-')");
  }
  SegmentConfig s;
  s.mark = r.mark(n);
  const std::string& kind = e.key_at(0);
  const Node body = e.require(kind);
  const std::string bp = e.path(kind);
  s.kind =
      static_cast<SegmentConfig::Kind>(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin());

  switch (s.kind) {
    case SegmentConfig::Kind::ramp: {
      const Map m(r, body, bp, {"to", "steps"});
      s.to = m.number("to");
      s.steps = m.integer("steps", 1);
      break;
    }
    case SegmentConfig::Kind::hold: {
      const Map m(r, body, bp, {"steps"});
      s.steps = m.integer("steps", 1);
      break;
    }
    case SegmentConfig::Kind::cycle: {
      const Map m(r, body, bp,
                  {"amplitude", "mean", "cycles", "steps_per_cycle", "shape", "growth"});
      s.amplitude = m.number("amplitude");
      s.mean = m.number_or("mean", 0.0);
      s.cycles = m.integer("cycles", 1);
      if (m.has("shape")) {
        s.shape = static_cast<SegmentConfig::Wave>(
            r.word(*m.get("shape"), m.path("shape"), "wave shape", {"sine", "triangle"}));
      }
      // A triangle needs its two peaks and two zero crossings sampled at least once.
      s.steps_per_cycle =
          m.integer("steps_per_cycle", s.shape == SegmentConfig::Wave::triangle ? 4 : 2);
      s.growth = m.has("growth") ? m.positive("growth") : 1.0;
      const double last = std::abs(s.amplitude) * std::pow(s.growth, s.cycles - 1);
      if (!std::isfinite(last)) {
        r.fail(*m.get("growth"), m.path("growth"),
               "the amplitude of the last cycle overflows (amplitude*growth^(cycles-1))");
      }
      break;
    }
    case SegmentConfig::Kind::table: {
      const Map m(r, body, bp, {"values"});
      const std::string key = m.path("values");
      const Node list = r.sequence(m.require("values"), key, "numbers");
      for (std::size_t i = 0; i < list.size(); ++i)
        s.values.push_back(r.number(list[i], item(key, i)));
      break;
    }
    case SegmentConfig::Kind::file: {
      const Map m(r, body, bp, {"path"});
      const Node p = m.require("path");
      s.path = r.text(p, m.path("path"));
      if (s.path.empty()) r.fail(p, m.path("path"), "the path is empty");
      s.values = read_history_file(r, p, m.path("path"), s.path);
      break;
    }
    case SegmentConfig::Kind::repeat: {
      const Map m(r, body, bp, {"times", "segments"});
      s.times = m.integer("times", 1);
      s.segments = read_segments(r, m.require("segments"), m.path("segments"));
      break;
    }
  }
  return s;
}

std::vector<SegmentConfig> read_segments(const Reader& r, const Node& n, const std::string& key) {
  const Node list = r.sequence(n, key, "segments");
  std::vector<SegmentConfig> out;
  for (std::size_t i = 0; i < list.size(); ++i)
    out.push_back(read_segment(r, list[i], item(key, i)));
  return out;
}

// Steps a segment expands into, in floating point so that nested repeats cannot overflow.
double count_steps(const SegmentConfig& s) {
  switch (s.kind) {
    case SegmentConfig::Kind::ramp:
    case SegmentConfig::Kind::hold:
      return s.steps;
    case SegmentConfig::Kind::cycle:
      return static_cast<double>(s.cycles) * s.steps_per_cycle;
    case SegmentConfig::Kind::table:
    case SegmentConfig::Kind::file:
      return static_cast<double>(s.values.size());
    case SegmentConfig::Kind::repeat: {
      double inner = 0.0;
      for (const auto& c : s.segments) inner += count_steps(c);
      return s.times * inner;
    }
  }
  return 0.0;
}

void read_history(const Reader& r, const Node& n, HistoryConfig& history) {
  const Map m(r, n, "history", {"control", "segments"});
  history.mark = r.mark(n);
  history.control = static_cast<Control>(
      r.word(m.require("control"), m.path("control"), "control", {"moment", "twist"}));
  const Node list = m.require("segments");
  history.segments = read_segments(r, list, m.path("segments"));
  double total = 0.0;
  for (const auto& s : history.segments) total += count_steps(s);
  if (total > static_cast<double>(max_history_steps)) {
    std::ostringstream msg;
    msg << "the history expands to " << total << " steps; at most " << max_history_steps
        << " are accepted";
    r.fail(list, m.path("segments"), msg.str());
  }
}

// ---------------------------------------------------------------------------------------------
// solver, output

void read_solver(const Reader& r, const Node& n, SolverConfig& solver) {
  const Map m(r, n, "solver",
              {"method", "operator", "tolerance", "max_iterations", "max_bisections", "rings", "nested_start", "preconditioner"});
  solver.mark = r.mark(n);
  if (m.has("method")) {
    solver.method = static_cast<Method>(r.word(*m.get("method"), m.path("method"), "method",
                                               std::vector<std::string>(std::begin(method_names), std::end(method_names))));
    solver.method_mark = r.mark(*m.get("method"));
  }
  if (m.has("operator")) {
    solver.operator_kind = static_cast<OperatorChoice>(
        r.word(*m.get("operator"), m.path("operator"), "operator", {"auto", "dense", "fft"}));
    solver.operator_mark = r.mark(*m.get("operator"));
  }
  if (m.has("preconditioner"))
    solver.lattice_preconditioner =
        r.word(*m.get("preconditioner"), m.path("preconditioner"), "preconditioner", {"auto", "diagonal"}) == 0;
  if (m.has("nested_start"))
    solver.nested_start = r.word(*m.get("nested_start"), m.path("nested_start"), "nested_start", {"auto", "off"}) == 0;
  if (m.has("rings")) {
    solver.rings = m.integer("rings", 2, max_rings);
    solver.rings_mark = r.mark(*m.get("rings"));
  }
  if (m.has("tolerance")) {
    const Node t = *m.get("tolerance");
    solver.tolerance = r.number(t, m.path("tolerance"));
    if (!(solver.tolerance > 0.0 && solver.tolerance < 1.0)) {
      r.fail(t, m.path("tolerance"), "must satisfy 0 < tolerance < 1, got " + t.Scalar());
    }
  }
  if (m.has("max_iterations")) solver.max_iterations = m.integer("max_iterations", 1);
  if (m.has("max_bisections")) solver.max_bisections = m.integer("max_bisections", 0, 30);
}

void read_output(const Reader& r, const Node& n, OutputConfig& output) {
  const Map m(r, n, "output", {"file", "csv", "fields", "compression"});
  for (const char* key : {"file", "csv"}) {
    if (!m.has(key)) continue;
    const Node v = *m.get(key);
    std::string s = r.text(v, m.path(key));
    if (s.empty()) r.fail(v, m.path(key), "the path is empty (leave the key out for the default)");
    (std::string_view(key) == "file" ? output.file : output.csv) = std::move(s);
    (std::string_view(key) == "file" ? output.file_mark : output.csv_mark) = r.mark(v);
  }
  if (m.has("fields")) {
    const Node list = *m.get("fields");
    const std::string key = m.path("fields");
    output.fields_mark = r.mark(list);
    if (!list.IsSequence())
      r.fail(list, key, "expected a list of traction, state, got " + describe(list));
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (r.word(list[i], item(key, i), "field", {"traction", "state"}) == 0)
        output.traction = true;
      else
        output.state = true;
    }
  }
  if (m.has("compression")) {  // true: the default level; false (or 0): none; else a deflate level
    const Node c = *m.get("compression");
    const std::string key = m.path("compression"), s = c.IsScalar() ? c.Scalar() : "";
    if (s == "true" || s == "false")
      output.compression = s == "true" ? default_compression : 0;
    else if (c.IsScalar() && parse_number(s))
      output.compression = r.integer(c, key, 0, 9);
    else
      r.fail(c, key, "expected true, false or a deflate level 0 to 9, got " + describe(c));
  }
}

// ---------------------------------------------------------------------------------------------

SceneConfig read_scene(const Reader& r, const Node& root, SceneConfig scene) {
  if (root.IsNull()) throw InputError(Mark{r.file(), 1, 1}, "", "the scene file is empty");
  const Map m(r, root, "",
              {"title", "bodies", "friction", "contact", "grid", "history", "solver", "output"});
  // Required sections first, so that a missing one is reported before any detail.
  for (const char* key : {"bodies", "contact", "grid", "history"}) m.require(key);

  if (m.has("title")) scene.title = r.text(*m.get("title"), "title");
  read_bodies(r, m.require("bodies"), scene);
  if (m.has("friction")) scene.friction = m.positive("friction");
  read_contact(r, m.require("contact"), scene);
  if (scene.contact.hertz && !scene.friction) {
    r.fail(root, "friction",
           "missing key 'friction' (the Hertz contact takes its Coulomb coefficient from it)");
  }
  for (std::size_t i = 0; i < scene.contact.regions.size(); ++i) {
    if (!scene.contact.regions[i].friction && !scene.friction) {
      throw InputError(scene.contact.regions[i].mark, "friction",
                       "missing key 'friction': contact.regions[" + std::to_string(i) +
                           "] has no friction of its own, so the scene-wide friction is needed");
    }
  }
  read_grid(r, m.require("grid"), scene.grid);
  read_history(r, m.require("history"), scene.history);
  if (m.has("solver")) read_solver(r, *m.get("solver"), scene.solver);
  if (m.has("output")) read_output(r, *m.get("output"), scene.output);
  // Marks of keys left out point at the section that would hold them, else at the file.
  for (Mark* k : {&scene.solver.method_mark, &scene.solver.operator_mark, &scene.solver.rings_mark})
    if (k->line == 0) *k = scene.solver.mark.line ? scene.solver.mark : Mark{r.file(), 1, 1};
  resolved_method(scene);  // a solver choice the scene cannot take is bad input now, not at set-up
  return scene;
}

}  // namespace

namespace {

// Counts documents and remembers where the last one starts; the values themselves are not needed.
struct DocumentCounter final : YAML::EventHandler {
  int documents = 0;
  YAML::Mark start;
  void OnDocumentStart(const YAML::Mark& m) override { ++documents, start = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

std::string axisymmetric_contact_obstacle(const SceneConfig& scene) {
  if (scene.contact.hertz) return "";
  const auto& regions = scene.contact.regions;
  if (regions.size() != 1)
    return "the contact has " + std::to_string(regions.size()) + " regions, not one circle";
  const char* shapes[] = {"circle", "ellipse", "rectangle", "polygon"};
  if (regions[0].shape != Shape::circle)
    return std::string("the contact is a ") + shapes[static_cast<int>(regions[0].shape)] + ", not a circle";
  return "";  // a circle takes uniform or Hertz pressure only, both axisymmetric
}

Method resolved_method(const SceneConfig& scene) {
  const SolverConfig& s = scene.solver;
  if (s.rings > max_rings)  // the scene file refuses it; a study's --grids may ask for it
    throw InputError(s.rings_mark, "solver.rings",
                     "must be between 2 and " + std::to_string(max_rings) + ", got " + std::to_string(s.rings));
  const bool fields = scene.output.traction || scene.output.state;
  const std::string contact = axisymmetric_contact_obstacle(scene);
  if (s.method == Method::axisym) {
    if (!contact.empty())
      throw InputError(s.method_mark, "solver.method",
                       "axisym solves one circle with an axisymmetric pressure in rings (contact.hertz, or a "
                       "single circle region with uniform or Hertz pressure), but " + contact +
                           "; use method: cone (or auto) for this contact");
    if (s.operator_kind != OperatorChoice::automatic)
      throw InputError(s.operator_mark, "solver.operator",
                       "method axisym has no influence operator to choose (the rings have their own "
                       "matrix); leave operator out, or use method: cone for the 2D grid");
    return Method::axisym;
  }
  Method m = s.method;
  std::string why_not;  // why auto keeps the 2D grid
  if (m == Method::automatic) {
    why_not = !contact.empty() ? contact
              : fields          ? std::string("it asks for fields in output.fields")
              : s.operator_kind != OperatorChoice::automatic ? std::string("it sets solver.operator")
                                                             : std::string();
    m = why_not.empty() ? Method::axisym : Method::cone;
  }
  if (m != Method::axisym && s.rings > 0)
    throw InputError(s.rings_mark, "solver.rings",
                     "rings apply to the axisymmetric ring path, which this scene does not take (" +
                         (why_not.empty() ? "solver.method is " + std::string(method_names[static_cast<int>(m)])
                                          : why_not) +
                         "); leave rings out, or see solver.method: axisym in docs/SCENE.md");
  return m;
}

SceneConfig parse_scene(const std::string& text, const std::string& name,
                        const std::string& base_dir) {
  const Reader r(name, base_dir.empty() ? fs::path(".") : fs::path(base_dir));
  // The first document with YAML::Load, and a second one looked for by at most two parser calls:
  // yaml-cpp 0.7's LoadAll never ends on some malformed input (a leading ',').
  Node doc;
  try {
    doc = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    if (parser.HandleNextDocument(counter) && parser.HandleNextDocument(counter))
      throw InputError(Mark{name, counter.start.line + 1, counter.start.column + 1}, "",
                       "the scene file holds more than one YAML document");
  } catch (const YAML::Exception& e) {
    const Mark mark =
        e.mark.is_null() ? Mark{name, 0, 0} : Mark{name, e.mark.line + 1, e.mark.column + 1};
    throw InputError(mark, "", "malformed YAML: " + e.msg);
  }
  SceneConfig scene;
  scene.path = name;
  scene.text = text;
  return read_scene(r, doc, std::move(scene));
}

SceneConfig load_scene(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(Mark{path, 0, 0}, "", "the scene file does not exist");
  if (fs::is_directory(path, ec))
    throw InputError(Mark{path, 0, 0}, "", "this is a folder, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Mark{path, 0, 0}, "", "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(Mark{path, 0, 0}, "", "cannot read the scene file");
  fs::path dir = fs::path(path).parent_path();
  return parse_scene(text.str(), path, dir.empty() ? "." : dir.string());
}

}  // namespace torslip
