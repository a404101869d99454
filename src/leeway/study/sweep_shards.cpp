#include "leeway/study/sweep_shards.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "leeway/core/error.hpp"
#include "leeway/io/atomic_file.hpp"

namespace leeway::study {

namespace {

bool parse_size(const std::string& s, std::size_t& v) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && ptr == s.data() + s.size() && !s.empty();
}

std::string slurp(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(fmt::format("{}: no {} there (is it a shard's --out folder?)", path, what));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The records of a CSV text, each with its newline: a newline inside a quoted field (a message)
// does not end one.
std::vector<std::string_view> records(std::string_view text) {
  std::vector<std::string_view> out;
  bool quoted = false;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"') quoted = !quoted;
    else if (text[i] == '\n' && !quoted) {
      out.push_back(text.substr(start, i + 1 - start));
      start = i + 1;
    }
  }
  if (start < text.size()) out.push_back(text.substr(start));  // no newline at the end: kept, and refused
  return out;
}

}  // namespace

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t k = 0, n = 0;
  if (slash == std::string::npos || !parse_size(text.substr(0, slash), k) || !parse_size(text.substr(slash + 1), n) ||
      n == 0 || k >= n)
    throw core::InputError(fmt::format(
        "--shard {}: expected K/N with 0 <= K < N (shard K of N, numbered from 0 as a Slurm array "
        "--array=0-(N-1) numbers its tasks)",
        text));
  return {k, n};
}

std::string grid_fingerprint(const std::string& scenario_text, const std::string& scenario_source,
                             const std::vector<std::string>& base_overrides, const std::vector<SweepAxis>& axes) {
  std::uint64_t h = 14695981039346656037ull;
  const auto mix = [&](std::string_view s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0xff;  // a separator no text holds (the texts are ASCII), so "ab","c" differs from "a","bc"
    h *= 1099511628211ull;
  };
  mix(scenario_text);
  mix(scenario_source);
  for (const auto& o : base_overrides) mix(o);
  for (const auto& a : axes) {
    mix(a.key);
    for (const auto& v : a.values) mix(v);
  }
  return fmt::format("{:016x}", h);
}

void write_shard_manifest(const std::string& dir, const ShardManifest& m) {
  nlohmann::ordered_json j;
  j["shard"] = m.shard;
  j["shards"] = m.shards;
  j["combinations"] = m.combinations;
  j["runs"] = m.runs;
  j["finished"] = m.finished;
  j["complete"] = m.complete;
  j["grid"] = m.grid;
  j["scenario"] = m.scenario;
  j["set"] = m.overrides;
  j["vary"] = m.vary;
  io::write_file_atomically(dir + "/" + kShardManifest, j.dump(2) + "\n");
}

ShardManifest read_shard_manifest(const std::string& dir) {
  const std::string path = dir + "/" + kShardManifest;
  const std::string text = slurp(path, kShardManifest);
  ShardManifest m;
  try {
    const auto j = nlohmann::json::parse(text);
    const auto get = [&](const char* key, auto& v) {
      if (!j.contains(key)) throw core::InputError(fmt::format("{}: no key '{}'", path, key));
      try {
        j.at(key).get_to(v);
      } catch (const nlohmann::json::exception&) {
        throw core::InputError(fmt::format("{}: '{}' = {} is not of the right type", path, key, j.at(key).dump()));
      }
    };
    get("shard", m.shard);
    get("shards", m.shards);
    get("combinations", m.combinations);
    get("runs", m.runs);
    get("finished", m.finished);
    get("complete", m.complete);
    get("grid", m.grid);
    get("scenario", m.scenario);
    get("set", m.overrides);
    get("vary", m.vary);
  } catch (const nlohmann::json::parse_error& e) {
    throw core::InputError(fmt::format("{}: not JSON ({})", path, e.what()));
  }
  if (m.shards == 0 || m.shard >= m.shards)
    throw core::InputError(fmt::format("{}: shard {} of {} is not a shard (0 <= shard < shards)", path, m.shard, m.shards));
  return m;
}

std::size_t merge_sweep_shards(const std::string& out_path, const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) throw core::InputError("sweep merge: no shard folders given");
  struct Shard {
    std::string dir;
    ShardManifest manifest;
    std::string text;
    std::vector<std::string_view> rows;  // header first
  };
  std::vector<Shard> shards;
  for (const auto& d : shard_dirs) {
    Shard s{d, read_shard_manifest(d), slurp(d + "/sweep.csv", "sweep.csv"), {}};
    s.rows = records(s.text);
    shards.push_back(std::move(s));
  }
  const auto& first = shards.front();
  const std::size_t n = first.manifest.shards;
  std::vector<const Shard*> by_number(n, nullptr);
  for (const auto& s : shards) {
    const auto& m = s.manifest;
    if (m.grid != first.manifest.grid || m.shards != n || m.combinations != first.manifest.combinations)
      throw core::InputError(fmt::format(
          "sweep merge: {} is shard {}/{} of grid {} ({} combinations), {} is shard {}/{} of grid {} ({}): not "
          "the same sweep",
          s.dir, m.shard, m.shards, m.grid, m.combinations, first.dir, first.manifest.shard, n, first.manifest.grid,
          first.manifest.combinations));
    if (by_number[m.shard])
      throw core::InputError(fmt::format("sweep merge: shard {}/{} given twice ({} and {})", m.shard, n,
                                         by_number[m.shard]->dir, s.dir));
    if (!m.complete)
      throw core::InputError(fmt::format("sweep merge: {} (shard {}/{}) was interrupted after {} of its {} runs: "
                                         "rerun it first",
                                         s.dir, m.shard, n, m.finished, m.runs));
    const std::size_t expected = m.combinations > m.shard ? (m.combinations - m.shard - 1) / n + 1 : 0;
    if (m.runs != expected || m.finished != m.runs || s.rows.size() != m.runs + 1 || s.rows.back().back() != '\n')
      throw core::InputError(fmt::format("sweep merge: {}/sweep.csv has {} rows, its shard.json says {} of {} "
                                         "(shard {}/{} of {} combinations has {}): incomplete or edited",
                                         s.dir, s.rows.empty() ? 0 : s.rows.size() - 1, m.finished, m.runs, m.shard,
                                         n, m.combinations, expected));
    if (s.rows.front() != first.rows.front())
      throw core::InputError(fmt::format("sweep merge: {}/sweep.csv's header differs from {}'s", s.dir, first.dir));
    by_number[m.shard] = &s;
  }
  std::vector<std::size_t> missing;
  for (std::size_t k = 0; k < n; ++k)
    if (!by_number[k]) missing.push_back(k);
  if (!missing.empty())
    throw core::InputError(fmt::format("sweep merge: shards {} of {} missing (given: {})", fmt::join(missing, ", "), n,
                                       fmt::join(shard_dirs, " ")));
  io::AtomicFile out(out_path);
  out.stream() << first.rows.front();
  const std::size_t combinations = first.manifest.combinations;
  for (std::size_t i = 0; i < combinations; ++i) out.stream() << by_number[i % n]->rows[1 + i / n];
  out.publish();
  return combinations;
}

}  // namespace leeway::study
