#include "sim/log/summary_file.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/config/config_error.h"
#include "core/config/config_schema.h"
#include "core/io/text_file.h"

namespace vmsim {
namespace {

constexpr unsigned long long kMaxTicks = 1ull << 53;  // the most a run counts (kMaxPhysicsSteps)
const char* const kWhatSummaryIs = "summary.json is the JSON object `vmsim run` writes (status, reason, metrics)";

// "LINE:COLUMN" (1-based) of byte `offset` of `text`.
std::string lineColumnAt(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  const std::size_t start = offset == 0 ? 0 : text.rfind('\n', offset - 1);
  const std::size_t column = start == std::string::npos ? offset + 1 : offset - start;
  return std::to_string(line) + ":" + std::to_string(column);
}

// "PATH:LINE:COLUMN: key 'KEY'" at the first "KEY" of the text (vmsim writes each key once).
std::string keyPlace(const std::string& path, const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\"" + key + "\"");
  return path + ":" + (at == std::string::npos ? std::string("1:1") : lineColumnAt(text, at)) + ": key '" + key + "'";
}

// The parser's message without its "[json.exception.parse_error.101] parse error at ...: " prefix;
// the file's text it quotes ("last read: '...'") is cut when huge, the parser's own words kept.
std::string parseMessage(const nlohmann::json::parse_error& e) {
  std::string what = e.what();
  const std::size_t colon = what.find(": ", what.find("parse error"));
  if (colon != std::string::npos) what = what.substr(colon + 2);
  const std::string quote = "; last read: '";
  const std::size_t from = what.find(quote), to = what.rfind('\'');
  if (from == std::string::npos || to < from + quote.size()) return what;
  const std::size_t start = from + quote.size();
  return what.substr(0, start) + clipForMessage(what.substr(start, to - start)) + what.substr(to);
}

RunStatus statusOf(const nlohmann::json& j, const std::string& where) {
  const auto it = j.find("status");
  const std::string v = it == j.end() ? "" : it->is_string() ? it->get<std::string>() : clipForMessage(it->dump());
  if (v == "ok") return RunStatus::Ok;
  if (v == "diverged") return RunStatus::Diverged;
  if (v == "cancelled") return RunStatus::Cancelled;
  throw ConfigError(where + ": " +
                    (it == j.end() ? std::string("missing") : "'" + clipForMessage(v) + "' is not valid") +
                    "; choices are: ok, diverged, cancelled (" + kWhatSummaryIs + ")");
}

}  // namespace

SummaryFile readSummaryFile(const std::string& path) {
  SummaryFile s;
  if (inputFileProblem(path) == "does not exist") return s;
  const std::string text = readInputFile(path, "run summary");  // regular files of at most 64 MiB
  s.present = true;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path + ":" + lineColumnAt(text, e.byte == 0 ? 0 : e.byte - 1) +
                      ": not valid JSON: " + parseMessage(e) + "; " + kWhatSummaryIs);
  }
  if (!j.is_object()) {
    throw ConfigError(path + ":1:1: expected a JSON object, got a JSON " + std::string(j.type_name()) + "; " +
                      kWhatSummaryIs);
  }
  s.status = statusOf(j, keyPlace(path, text, "status"));
  if (const auto reason = j.find("reason"); reason != j.end()) {
    if (!reason->is_string()) throw ConfigError(keyPlace(path, text, "reason") + ": expected a text");
    s.reason = reason->get<std::string>();
  }
  if (const auto ticks = j.find("control_ticks"); ticks != j.end()) {
    const bool whole = ticks->is_number_unsigned() ? ticks->get<unsigned long long>() <= kMaxTicks
                                                   : ticks->is_number_integer() && ticks->get<long long>() >= 0;
    if (!whole) {
      throw ConfigError(keyPlace(path, text, "control_ticks") + ": '" + clipForMessage(ticks->dump()) +
                        "' is not a whole number >= 0");
    }
    s.control_ticks = static_cast<long>(ticks->get<long long>());
  }
  return s;
}

}  // namespace vmsim
