#include "tools/shard.h"

#include <string_view>

#include "retarget/scene/input_error.h"
#include "tools/cli_values.h"

namespace crowd::tools {

Shard parse_shard(const std::string& text, const std::string& by) {
  const auto fail = [&](const std::string& why) {
    return retarget::InputError("--shard " + text + ": " + why + " (expected I/N, shard I of N counted from 0, e.g. 0/4)");
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw fail("not a shard");
  const auto index = parse_integer(std::string_view(text).substr(0, slash));
  const auto count = parse_integer(std::string_view(text).substr(slash + 1));
  if (!index || !count) throw fail("not a shard");
  if (*count < 1 || *count > kMaxShards) throw fail("N must be between 1 and " + std::to_string(kMaxShards));
  if (*index < 0 || *index >= *count) throw fail("I must be between 0 and N - 1");
  Shard shard{*index, *count, ShardBy::Frames};
  if (by == "characters") {
    shard.by = ShardBy::Characters;
  } else if (by != "frames") {
    throw retarget::InputError("--shard-by " + by + ": expected frames or characters");
  }
  return shard;
}

std::string to_string(ShardBy by) { return by == ShardBy::Frames ? "frames" : "characters"; }

IndexRange shard_part(const Shard& shard, int first, int total) {
  if (total < shard.count)
    throw retarget::InputError("--shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                               ": the job has " + std::to_string(total) + " " + to_string(shard.by) +
                               ", fewer than its shards; use at most " + std::to_string(total) + " shards");
  // 64-bit products: a million characters times ten thousand shards overflows an int.
  const auto begin = static_cast<long long>(total) * shard.index / shard.count;
  const auto end = static_cast<long long>(total) * (shard.index + 1) / shard.count;
  return {first + static_cast<int>(begin), static_cast<int>(end - begin)};
}

std::string shard_folder_name(int index, int count) {
  const std::string digits = std::to_string(index);
  const std::size_t width = std::to_string(count - 1).size();
  return "shard-" + std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits + "-of-" +
         std::to_string(count);
}

}  // namespace crowd::tools
