// Fuzz target: the scene reader (retarget/scene/scene.h), with everything a scene reads besides itself.
// The scene is read as a builtin one ("builtin:fuzz.json"), so its curve, samples and skeleton
// files are the shipped ones under scenes/ and nothing of the file system; its "bvh:" and "gltf:"
// kinds are read from the data folder by assets/'s readers, as the `crowd` command reads them.
#include <bit>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "assets/kind_assets.h"
#include "retarget/scene/kind_asset.h"
#include "retarget/scene/scene.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/skeleton_contract.h"

namespace {

namespace fs = std::filesystem;
using crowd::retarget::InputError;
using crowd::retarget::KindAsset;
using crowd::retarget::KindAssetOptions;

void register_remembering_readers();

// A kind asset is read once per file and options, and a refusal remembered as well: a mutation of
// a scene that names a glTF character must cost the fuzzer a JSON parse, not a glTF load. The
// memory is bounded, since every mutation of "units" is another key.
std::shared_ptr<const KindAsset> read_once(const std::string& scheme, const fs::path& path,
                                           const KindAssetOptions& options) {
  using Key = std::tuple<std::string, std::string, bool, std::uint32_t, std::uint32_t>;
  struct Read {
    std::shared_ptr<const KindAsset> asset;
    std::string refusal;
  };
  constexpr std::size_t kMaxRemembered = 32;
  static std::map<Key, Read> remembered;
  const Key key{scheme, path.string(), options.units.has_value(),
                std::bit_cast<std::uint32_t>(options.units.value_or(0.0f)), std::bit_cast<std::uint32_t>(options.facing_deg)};
  auto found = remembered.find(key);
  if (found == remembered.end()) {
    if (remembered.size() >= kMaxRemembered) remembered.clear();
    Read read;
    // The registry hands out one reader per scheme: assets/'s own for this read, then these again.
    crowd::assets::register_kind_assets();
    try {
      read.asset = crowd::retarget::load_kind_asset(scheme, path, options);
    } catch (const InputError& e) {
      read.refusal = e.what();
    }
    register_remembering_readers();
    found = remembered.emplace(key, std::move(read)).first;
  }
  if (!found->second.asset) throw InputError(found->second.refusal);
  return found->second.asset;
}

void register_remembering_readers() {
  for (const std::string scheme : {"bvh", "gltf"})
    crowd::retarget::register_kind_asset_loader(scheme, [scheme](const fs::path& path, const KindAssetOptions& options) {
      return read_once(scheme, path, options);
    });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowd;
  static const bool registered = (register_remembering_readers(), true);
  (void)registered;
  const auto scene =
      fuzz::parsed([&] { return retarget::parse_scene(fuzz::text_of(data, size), "builtin:fuzz.json"); });
  if (!scene) return 0;
  // What the crowd builds on: every kind's skeleton keeps the contract and has the chains it drives.
  for (const retarget::KindSpec& kind : scene->characters.kinds) {
    fuzz::check_skeleton(kind.skeleton, "parse_scene (kind \"" + kind.name + "\")");
    for (const std::string& chain : {kind.chain, kind.mirror_chain})
      if (!chain.empty() && !kind.skeleton.find_chain(chain))
        fuzz::broken("parse_scene gave kind \"" + kind.name + "\" chain \"" + chain + "\", which its skeleton lacks");
  }
  if (scene->characters.kinds.empty()) fuzz::broken("parse_scene gave a scene without kinds");
  return 0;
}
