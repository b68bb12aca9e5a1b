#include "sweep/sweep_spec.h"

#include <algorithm>
#include <cctype>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

#include "core/config/config.h"
#include "core/config/config_where.h"
#include "core/config/yaml_text.h"
#include "core/io/text_file.h"
#include "sweep/sweep_metrics.h"

namespace vmsim {
namespace fs = std::filesystem;
namespace {

// The file's text, or "" if it cannot be read (then it does not change the fingerprint).
std::string fileText(const std::string& path) {
  std::string text;
  readTextFile(path, &text);
  return text;
}

}  // namespace

const char* const kSweepNameRule =
    "a name is 1 to 100 letters, digits and _ - . + (not starting with '.' or '-'), no '/' or other path";

bool isPlainSweepName(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.' || name[0] == '-') return false;
  for (unsigned char c : name) {
    if (!std::isalnum(c) && c != '_' && c != '-' && c != '.' && c != '+') return false;
  }
  return true;
}

namespace {

const std::vector<std::string> kTopKeys = {"base", "name", "set", "runs", "grid", "rank_by"};
const std::vector<std::string> kRunKeys = {"label", "set"};

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

bool isSection(const std::string& key) {
  for (const SchemaEntry& e : configSchema()) {
    const std::string k = e.key;
    if (k.size() > key.size() && k.compare(0, key.size(), key) == 0 && k[key.size()] == '.') return true;
  }
  return false;
}

std::vector<std::string> schemaKeys() {
  std::vector<std::string> keys;
  for (const SchemaEntry& e : configSchema()) keys.push_back(e.key);
  return keys;
}

// 64-bit FNV-1a.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0xff;  // separator
    h *= 1099511628211ull;
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof(buf), "%016" PRIx64, h);
    return buf;
  }
};

class Parser {
 public:
  Parser(std::string source, std::string base_dir) : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
    throw ConfigError(markText(source_, at) + (key.empty() ? "" : ": key '" + clipForMessage(key) + "'") + ": " + what);
  }

  std::string origin(const YAML::Node& at) const {
    const YAML::Mark m = at.Mark();
    if (m.is_null()) return source_;
    return source_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  }

  void checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& where) const {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, where, "a key must be a name, not '" + valueText(kv.first) + "'");
      const std::string k = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        const std::string near = nearestWord(k, allowed);
        fail(kv.first, k,
             "unknown " + where + " key" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                 "; valid keys are: " + join(allowed, ", "));
      }
    }
  }

  // Flattens {a: {b: 1}, c.d: 2} to [(a.b, 1), (c.d, 2)], checking every key against the schema.
  // grid: the leaves are non-empty lists of alternatives.
  void flatten(const YAML::Node& map, const std::string& prefix, bool grid,
               std::vector<std::pair<std::string, YAML::Node>>* out, std::vector<YAML::Node>* key_nodes) const {
    if (!map.IsMap()) {
      fail(map, prefix.empty() ? (grid ? "grid" : "set") : prefix,
           grid ? "expected a mapping of config keys to lists of values, e.g. {controller.gain: [1, 10]}"
                : "expected a mapping of config keys to values, e.g. {controller.gain: 10}");
    }
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, prefix, "a key must be a name, not '" + valueText(kv.first) + "'");
      const std::string name = kv.first.Scalar();
      const std::string key = prefix.empty() ? name : prefix + "." + name;
      if (findSchemaEntry(key)) {
        if (grid && (!kv.second.IsSequence() || kv.second.size() == 0)) {
          fail(kv.second, key,
               "a grid value is a non-empty list of alternatives, e.g. " + key + ": [a, b]; got '" +
                   clipForMessage(valueText(kv.second)) + "'");
        }
        for (const auto& done : *out) {
          if (done.first == key) fail(kv.first, key, "given twice");
        }
        out->emplace_back(key, kv.second);
        key_nodes->push_back(kv.first);
      } else if (isSection(key) && kv.second.IsMap()) {
        flatten(kv.second, key, grid, out, key_nodes);
      } else {
        std::string near = nearestWord(key, schemaKeys());
        fail(kv.first, key,
             "unknown config key" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                 "; `vmsim schema` lists the keys");
      }
    }
  }

  SweepSpec parse(const std::string& text, const std::vector<std::string>& extra) {
    const YAML::Node root = loadTopLevel(text);
    SweepSpec s;
    s.path = source_;
    parseBase(root, &s);
    s.name = parseName(root);
    if (root["rank_by"]) s.rank_by = parseRankBy(root["rank_by"], &s);
    if (root["set"]) s.common = overrides(root["set"]);
    const std::vector<Variant> variants = parseRuns(root);
    const Grid grid = parseGrid(root, variants);
    s.varied_keys = variedKeys(variants, grid);
    addCommandLineOverrides(extra, &s);
    expand(variants, grid, &s);
    s.fingerprint = fingerprint(s);
    return s;
  }

 private:
  // An entry of `runs:` (one unnamed entry when there is no `runs:`).
  struct Variant {
    std::string label;
    std::vector<SweepOverride> set;
  };
  // The flattened `grid:`: each key with its non-empty list of alternatives, in file order,
  // and the key's node (for messages).
  struct Grid {
    std::vector<std::pair<std::string, YAML::Node>> keys;
    std::vector<YAML::Node> key_nodes;
  };

  // The file as YAML: a mapping with only the top-level keys kTopKeys.
  YAML::Node loadTopLevel(const std::string& text) const {
    const YAML::Node root = parseYamlText(text, source_);  // syntax errors, keys given twice
    if (!root.IsMap()) fail(root, "(top level)", "a sweep file is a mapping with keys: " + join(kTopKeys, ", "));
    checkKeys(root, kTopKeys, "sweep");
    return root;
  }

  // base: required, a readable config file, resolved against the sweep file's directory.
  void parseBase(const YAML::Node& root, SweepSpec* s) const {
    if (!root["base"])
      fail(root, "base", "missing: the base config, relative to the sweep file (base: ../config.yaml)");
    const YAML::Node base = root["base"];
    if (!base.IsScalar() || base.Scalar().empty()) fail(base, "base", "expected a config file path");
    s->base_written = base.Scalar();
    fs::path bp(s->base_written);
    if (bp.is_relative()) bp = fs::path(base_dir_) / bp;
    s->base_path = bp.lexically_normal().string();
    const std::string base_problem = inputFileProblem(s->base_path);
    if (!base_problem.empty()) {
      fail(base, "base",
           "config file '" + s->base_path + "' " + base_problem +
               (base_problem == "does not exist" ? "" : std::string("; ") + kInputFileRule));
    }
  }

  // name: a directory name (out/sweeps/<name>), a plain file-name component, never a path;
  // default: the sweep file's stem.
  std::string parseName(const YAML::Node& root) const {
    std::string name = fs::path(source_).stem().string();
    if (root["name"]) {
      if (!root["name"].IsScalar() || root["name"].Scalar().empty()) fail(root["name"], "name", "expected a text");
      name = root["name"].Scalar();
      if (!isPlainSweepName(name)) {
        fail(root["name"], "name", "'" + clipForMessage(name) + "' is not a plain name; " + kSweepNameRule);
      }
    } else if (!isPlainSweepName(name)) {
      throw ConfigError(source_ + ": the sweep's name (its file name without .yaml) '" + clipForMessage(name) +
                        "' is not a plain name; give a 'name:' (" + kSweepNameRule + ")");
    }
    return name;
  }

  // rank_by: a name; whether it is a metric of the sweep is known once its runs are loaded
  // (checkRankBy), as the task, vehicle and effort metrics depend on them.
  std::string parseRankBy(const YAML::Node& r, SweepSpec* s) const {
    if (!r.IsScalar() || r.Scalar().empty())
      fail(r, "rank_by", "'" + clipForMessage(valueText(r)) + "' is not a metric name; `vmsim sweep` lists them");
    s->rank_by_where = markText(source_, r);
    return r.Scalar();
  }

  // A `set:` mapping (the top level's or a run's) as overrides, keys checked, in file order.
  std::vector<SweepOverride> overrides(const YAML::Node& set) const {
    std::vector<std::pair<std::string, YAML::Node>> kvs;
    std::vector<YAML::Node> keys;
    flatten(set, "", false, &kvs, &keys);
    std::vector<SweepOverride> out;
    for (const auto& [k, v] : kvs) out.push_back({k, valueText(v), origin(v)});
    return out;
  }

  // runs: a non-empty list of {label, set}; without it, one unnamed entry.
  std::vector<Variant> parseRuns(const YAML::Node& root) const {
    if (!root["runs"]) return {Variant{}};
    const YAML::Node runs = root["runs"];
    if (!runs.IsSequence() || runs.size() == 0) fail(runs, "runs", "expected a non-empty list of {label, set}");
    std::vector<Variant> variants;
    for (size_t i = 0; i < runs.size(); ++i) {
      const YAML::Node r = runs[i];
      const std::string at = "runs[" + std::to_string(i) + "]";
      if (!r.IsMap()) fail(r, at, "expected a mapping {label: text, set: {key: value, ...}}");
      checkKeys(r, kRunKeys, "run");
      Variant v;
      if (r["label"]) {
        if (!r["label"].IsScalar()) fail(r["label"], at + ".label", "expected a text");
        v.label = r["label"].Scalar();
      }
      if (r["set"]) v.set = overrides(r["set"]);
      variants.push_back(std::move(v));
    }
    return variants;
  }

  // grid: keys to lists of alternatives; a key is varied by the runs or by the grid, not both.
  Grid parseGrid(const YAML::Node& root, const std::vector<Variant>& variants) const {
    Grid grid;
    if (root["grid"]) flatten(root["grid"], "", true, &grid.keys, &grid.key_nodes);
    for (size_t g = 0; g < grid.keys.size(); ++g) {
      for (const Variant& v : variants) {
        for (const SweepOverride& o : v.set) {
          if (o.key == grid.keys[g].first) {
            fail(grid.key_nodes[g], grid.keys[g].first,
                 "set both by a run (" + o.origin + ") and by the grid; vary it in one place");
          }
        }
      }
    }
    return grid;
  }

  // The varied keys (results.csv columns): run keys in order of appearance, then grid keys.
  static std::vector<std::string> variedKeys(const std::vector<Variant>& variants, const Grid& grid) {
    std::vector<std::string> keys;
    for (const Variant& v : variants) {
      for (const SweepOverride& o : v.set) {
        if (std::find(keys.begin(), keys.end(), o.key) == keys.end()) keys.push_back(o.key);
      }
    }
    for (const auto& g : grid.keys) keys.push_back(g.first);
    return keys;
  }

  // Command-line overrides ("key=value"): added to `common`, checked as keys here; they may
  // not name a varied key.
  void addCommandLineOverrides(const std::vector<std::string>& extra, SweepSpec* s) const {
    for (const std::string& a : extra) {
      const size_t eq = a.find('=');
      if (eq == std::string::npos || eq == 0)
        throw ConfigError("--set " + clipForMessage(a) + ": expected KEY=VALUE, e.g. --set sim.duration=2");
      const std::string key = a.substr(0, eq);
      if (!findSchemaEntry(key)) {
        const std::string near = nearestWord(key, schemaKeys());
        throw ConfigError("--set " + clipForMessage(a) + ": unknown config key '" + clipForMessage(key) + "'" +
                          (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      if (std::find(s->varied_keys.begin(), s->varied_keys.end(), key) != s->varied_keys.end()) {
        throw ConfigError("--set " + clipForMessage(a) + ": key '" + clipForMessage(key) + "' is varied by the sweep " +
                          source_ + "; it cannot be set for all runs");
      }
      s->common.push_back({key, a.substr(eq + 1), "--set " + a});
    }
  }

  // Expands to s->runs: variants outer, grid inner (the last grid key varying fastest), at
  // most kMaxRuns. A run's overrides: common, then its variant's set, then its grid values.
  void expand(const std::vector<Variant>& variants, const Grid& grid, SweepSpec* s) const {
    size_t combos = 1;
    for (const auto& g : grid.keys) combos *= g.second.size();
    const size_t kMaxRuns = 1000000;
    if (combos * variants.size() > kMaxRuns) {
      throw ConfigError(source_ + ": the sweep expands to " + std::to_string(combos * variants.size()) +
                        " runs; the limit is " + std::to_string(kMaxRuns));
    }
    for (const Variant& v : variants) {
      for (size_t c = 0; c < combos; ++c) {
        SweepRun run;
        run.index = s->runs.size();
        run.overrides = s->common;
        std::vector<std::string> parts;
        if (!v.label.empty()) parts.push_back(v.label);
        for (const SweepOverride& o : v.set) {
          run.overrides.push_back(o);
          if (v.label.empty()) parts.push_back(shortName(o.key, s->varied_keys) + "=" + o.value);
        }
        const std::vector<size_t> digit = gridDigits(grid, c);
        for (size_t g = 0; g < grid.keys.size(); ++g) {
          const YAML::Node value = grid.keys[g].second[digit[g]];
          run.overrides.push_back({grid.keys[g].first, valueText(value), origin(value)});
          parts.push_back(shortName(grid.keys[g].first, s->varied_keys) + "=" + valueText(value));
        }
        run.label = parts.empty() ? "base" : join(parts, ", ");
        s->runs.push_back(std::move(run));
      }
    }
  }

  // Grid combination c as one alternative per grid key, in mixed radix: the last key is the
  // fastest digit.
  static std::vector<size_t> gridDigits(const Grid& grid, size_t c) {
    std::vector<size_t> digit(grid.keys.size());
    size_t rest = c;
    for (size_t g = grid.keys.size(); g-- > 0;) {
      digit[g] = rest % grid.keys[g].second.size();
      rest /= grid.keys[g].second.size();
    }
    return digit;
  }

  // The leaf name for labels ("gain" for controller.gain), unless two varied keys share one.
  static std::string shortName(const std::string& key, const std::vector<std::string>& varied_keys) {
    const std::string leaf = key.substr(key.rfind('.') + 1);
    int same = 0;
    for (const std::string& k : varied_keys) same += k.substr(k.rfind('.') + 1) == leaf ? 1 : 0;
    return same > 1 ? key : leaf;
  }

  // What determines the results, hashed: the base text, the base's MJCF model file, every
  // run's label and overrides, rank_by. Files the MJCF includes are not read.
  static std::string fingerprint(const SweepSpec& s) {
    Fnv f;
    f.add("vmsim-sweep-1");
    f.add(fileText(s.base_path));
    try {
      const Config base_config = loadConfigFile(s.base_path);
      if (!base_config.model.mjcf_path.empty()) f.add(fileText(base_config.model.mjcf_path));
    } catch (const ConfigError&) {
      // a bad base is reported with its run when the runs' configs are loaded
    }
    f.add(s.rank_by);
    for (const SweepRun& r : s.runs) {
      f.add(r.label);
      for (const SweepOverride& o : r.overrides) f.add(o.assignment());
    }
    return f.hex();
  }

  std::string source_, base_dir_;
};

}  // namespace

SweepSpec parseSweepString(const std::string& text, const std::string& source_name, const std::string& base_dir,
                           const std::vector<std::string>& extra) {
  return Parser(source_name, base_dir).parse(text, extra);
}

void checkRankBy(const SweepSpec& spec, const std::vector<std::string>& metrics) {
  if (std::find(metrics.begin(), metrics.end(), spec.rank_by) != metrics.end()) return;
  const std::string near = nearestWord(spec.rank_by, metrics);
  throw ConfigError((spec.rank_by_where.empty() ? spec.path : spec.rank_by_where) + ": key 'rank_by': '" +
                    clipForMessage(spec.rank_by) + "' is not a metric of this sweep" +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                    "; its metrics are: " + join(metrics, ", "));
}

SweepSpec loadSweepFile(const std::string& path, const std::vector<std::string>& extra) {
  std::string text;
  text = readInputFile(path, "sweep file");
  return parseSweepString(text, path, fs::absolute(fs::path(path)).parent_path().string(), extra);
}

Config loadSweepRunConfig(const SweepSpec& spec, const SweepRun& run) {
  std::vector<std::string> assignments;
  for (const SweepOverride& o : run.overrides) assignments.push_back(o.assignment());
  const std::string which = "run " + std::to_string(run.index) + " (" + run.label + ")";
  try {
    return loadConfigFile(spec.base_path, assignments);
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    // applyOverride names an override's errors "--set <assignment>: ..."; point at the sweep file.
    for (const SweepOverride& o : run.overrides) {
      const std::string prefix = "--set " + o.assignment();
      if (msg.compare(0, prefix.size(), prefix) == 0 && o.origin.compare(0, 6, "--set ") != 0) {
        throw ConfigError(o.origin + ": " + which + msg.substr(prefix.size()));
      }
    }
    throw ConfigError(spec.path + ": " + which + ": " + msg);
  }
}

std::string configValueText(const Config& config, const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  // Descend through const handles (assigning a yaml-cpp node would re-bind the tree).
  const std::function<std::string(const YAML::Node&, size_t)> at = [&](const YAML::Node& n, size_t i) -> std::string {
    if (i == parts.size()) return valueText(n);
    if (!n.IsMap() || !n[parts[i]]) {
      const SchemaEntry* e = findSchemaEntry(key);
      return e ? e->default_yaml : "";
    }
    return at(n[parts[i]], i + 1);
  };
  const YAML::Node& root = config.tree;
  return at(root, 0);
}

Shard parseShard(const std::string& text) {
  const std::string where = "--shard " + text;
  const size_t slash = text.find('/');
  Shard s;
  try {
    size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no '/'");
    const std::string i = text.substr(0, slash), n = text.substr(slash + 1);
    s.index = std::stoi(i, &a);
    s.count = std::stoi(n, &b);
    if (a != i.size() || b != n.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw ConfigError(where + ": expected I/N with whole numbers, e.g. --shard 0/4 (shards 0/4 .. 3/4)");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw ConfigError(where + ": need N >= 1 and 0 <= I < N, e.g. --shard 0/4 (shards 0/4 .. 3/4)");
  }
  return s;
}

}  // namespace vmsim
