// One part of a render farmed out as N shards (`crowd render --shard I/N`): by frame range, or by
// character range for pose dumps of crowds too large for one machine. Parts are contiguous and
// balanced (their sizes differ by at most one), so shard I of N is the same part on every
// machine, and the N parts together are the whole job with nothing twice.
#pragma once
#include <string>

namespace crowd::tools {

enum class ShardBy { Frames, Characters };

struct Shard {
  int index = 0;  // 0 … count − 1
  int count = 1;
  ShardBy by = ShardBy::Frames;
};

// "I/N" with 0 ≤ I < N ≤ kMaxShards; `by` is "frames" or "characters". Throws
// retarget::InputError naming the option.
Shard parse_shard(const std::string& text, const std::string& by);

inline constexpr int kMaxShards = 10000;

std::string to_string(ShardBy by);

// A half-open range [first, first + count).
struct IndexRange {
  int first = 0;
  int count = 0;
};

// The shard's part of `total` items numbered from `first`. Throws retarget::InputError when there
// are fewer items than shards (a shard would have nothing to do).
IndexRange shard_part(const Shard& shard, int first, int total);

// The shard's folder inside the job's output folder: "shard-02-of-16" (the index padded to the
// width of the count, so that a listing sorts in shard order).
std::string shard_folder_name(int index, int count);

}  // namespace crowd::tools
