// Skeletons from other tools' files (a BVH's hierarchy, a glTF character's skin) for a scene's
// kinds, without retarget/ knowing those formats: assets/ registers a loader per scheme ("bvh",
// "gltf") and a kind's `"skeleton": "gltf:PATH"` asks the registry. What a loader returns may
// carry more than the skeleton (a glTF character's mesh, for the renderer), behind this base.
#pragma once
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "retarget/scene/skeleton.h"

namespace crowd::retarget {

struct KindAsset {
  virtual ~KindAsset() = default;
  std::string scheme;           // "bvh", "gltf"
  std::filesystem::path path;   // the file, resolved
  float units = 1.0f;           // metres per file unit, as applied
  float facing_deg = 0.0f;      // the file's heading, turned away (KindAssetOptions)
  Skeleton skeleton;            // joints and rest offsets in metres; no chains or limits
};

// How a scene asks for the file to be read.
struct KindAssetOptions {
  std::optional<float> units;  // metres per file unit; none: the format's default
  // The direction the model faces in its file, degrees about +Y from +Z (CesiumMan faces +X: 90).
  // The loader turns the model by the opposite so that, like every kind, it faces +Z.
  float facing_deg = 0.0f;
};

using KindAssetLoader =
    std::function<std::shared_ptr<const KindAsset>(const std::filesystem::path& path, const KindAssetOptions& options)>;

// Replaces the loader of `scheme`. Thread-safe; registered once at start-up (tools/, tests).
void register_kind_asset_loader(const std::string& scheme, KindAssetLoader loader);

// The registered loader's result; InputError when no loader is registered for `scheme`, and
// whatever the loader throws (InputError naming the file) otherwise.
std::shared_ptr<const KindAsset> load_kind_asset(const std::string& scheme, const std::filesystem::path& path,
                                                 const KindAssetOptions& options);

// The schemes with a loader, sorted, for messages.
std::vector<std::string> kind_asset_schemes();

// Where a scene's relative asset path is looked for after the scene's own folder: the folder in
// the environment variable CROWD_DATA_DIR, else the data folder beside the source tree this
// program was built from (../shared/data), if it exists.
std::optional<std::filesystem::path> asset_data_folder();

}  // namespace crowd::retarget
