#pragma once
// A sweep cut into shards that run apart (a Slurm job array, GNU parallel, several machines) and
// are joined into the sweep.csv that one unsharded run would have written, byte for byte.
//
// Shard K of N (0 <= K < N) runs the combinations whose grid index mod N is K, in grid order,
// and writes DIR/sweep.csv with their rows and DIR/shard.json, which says which shard it is, of
// which grid, and whether it finished. merge_sweep_shards interleaves the rows back.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "leeway/study/sweep.hpp"

namespace leeway::study {

inline constexpr const char* kShardManifest = "shard.json";

// "K/N" to {K, N}; core::InputError naming the text unless 0 <= K < N, N >= 1.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

// What shard.json records of a shard.
struct ShardManifest {
  std::size_t shard = 0, shards = 1;
  std::size_t combinations = 0;  // in the whole grid
  std::size_t runs = 0;          // this shard's combinations
  std::size_t finished = 0;      // rows in its sweep.csv
  bool complete = false;         // every run of the shard finished (not interrupted)
  std::string grid;              // fingerprint of the scenario text, the --set and the axes
  std::string scenario;          // for the reader: the scenario, --set and --vary as given
  std::vector<std::string> overrides, vary;
};

// The fingerprint of a grid: a hash (FNV-1a, 64 bits, in hex) of the scenario's text and source,
// the base overrides and every axis's key and values. Shards of one study share it.
std::string grid_fingerprint(const std::string& scenario_text, const std::string& scenario_source,
                             const std::vector<std::string>& base_overrides, const std::vector<SweepAxis>& axes);

// Writes DIR/shard.json (through a temporary renamed into place).
void write_shard_manifest(const std::string& dir, const ShardManifest& m);

// Reads DIR/shard.json; core::InputError naming the file and the key when it is not one.
ShardManifest read_shard_manifest(const std::string& dir);

// Joins the shards in `shard_dirs` (any order) into `out_path`: checks that they are the N
// shards 0..N-1 of one grid, each complete with its rows and the same header, and writes their
// rows in grid order through a temporary renamed into place. core::InputError names the shard
// folder and what is wrong with it (missing, repeated, of another grid, interrupted, short).
// Returns the number of rows written.
std::size_t merge_sweep_shards(const std::string& out_path, const std::vector<std::string>& shard_dirs);

}  // namespace leeway::study
