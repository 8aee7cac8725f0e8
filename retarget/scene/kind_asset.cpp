#include "retarget/scene/kind_asset.h"

#include <cstdlib>
#include <map>
#include <mutex>
#include <system_error>

#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, KindAssetLoader> loaders;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void register_kind_asset_loader(const std::string& scheme, KindAssetLoader loader) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.loaders[scheme] = std::move(loader);
}

std::shared_ptr<const KindAsset> load_kind_asset(const std::string& scheme, const std::filesystem::path& path,
                                                 const KindAssetOptions& options) {
  KindAssetLoader loader;
  {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    const auto found = r.loaders.find(scheme);
    if (found == r.loaders.end())
      throw InputError(scheme + ":" + path.string() + ": no reader for \"" + scheme + ":\" skeletons in this program");
    loader = found->second;
  }
  return loader(path, options);
}

std::vector<std::string> kind_asset_schemes() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> schemes;
  for (const auto& entry : r.loaders) schemes.push_back(entry.first);
  return schemes;
}

std::optional<std::filesystem::path> asset_data_folder() {
  std::error_code error;
  if (const char* folder = std::getenv("CROWD_DATA_DIR"); folder && *folder) return std::filesystem::path(folder);
#ifdef CROWD_DEFAULT_DATA_DIR
  const std::filesystem::path beside(CROWD_DEFAULT_DATA_DIR);
  if (std::filesystem::is_directory(beside, error)) return beside;
#endif
  return std::nullopt;
}

}  // namespace crowd::retarget
