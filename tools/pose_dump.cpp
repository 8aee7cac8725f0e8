#include "tools/pose_dump.h"

#include <cerrno>
#include <system_error>

#include <nlohmann/json.hpp>

#include "engine/atomic_file.h"
#include "retarget/method/character_retarget.h"
#include "retarget/scene/float_text.h"

namespace crowd::tools {
namespace {

void append_xyz(std::string& line, glm::vec3 p, char separator) {
  line += retarget::float_text(p.x);
  line += separator;
  line += retarget::float_text(p.y);
  line += separator;
  line += retarget::float_text(p.z);
}

// x, y, z, w: glTF's order, and that of most tools that read quaternions from text.
void append_xyzw(std::string& line, glm::quat q, char separator) {
  append_xyz(line, glm::vec3(q.x, q.y, q.z), separator);
  line += separator;
  line += retarget::float_text(q.w);
}

// The reach outcome and the mapping case of a drive result, as written in the dump.
std::string reach_name(const gpu::DriveResultGpu& r) {
  return retarget::to_string((r.flags & CROWD_DRIVE_DROPPED) != 0 ? retarget::ReachOutcome::Dropped
                             : r.clamped                          ? retarget::ReachOutcome::Clamped
                                                                  : retarget::ReachOutcome::Inside);
}

std::string case_name(const gpu::DriveResultGpu& r) {
  return retarget::to_string(static_cast<retarget::MappingCase>(r.flags & CROWD_DRIVE_CASE_MASK));
}

}  // namespace

PoseDump::PoseDump(std::filesystem::path path, const retarget::Scene& scene, std::size_t first_character)
    : path_(std::move(path)),
      temporary_(engine::temporary_name(path_)),
      scene_(scene),
      motion_(std::make_unique<retarget::CrowdMotion>(scene)),
      first_character_(first_character) {
  csv_ = path_.extension() == ".csv";
  // Before the first frame, not after the last: a dump that could not replace its path fails now.
  try {
    engine::check_replaceable(path_);
  } catch (const engine::OutputError& e) {
    throw engine::OutputError(std::string("--dump-poses ") + e.what());
  }
  engine::remove_abandoned_temporaries(path_);
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) engine::throw_write_failure("--dump-poses " + path_.string() + ": cannot create the file", errno);
  if (csv_) out_ << "frame,character,kind,item,index,x,y,z,error,clamped,reach,case,qx,qy,qz,qw\n";
}

PoseDump::~PoseDump() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void PoseDump::write_frame(int frame, std::span<const retarget::Character> characters,
                           std::span<const gpu::CharacterGpu> layout, std::span<const glm::vec3> joints,
                           std::span<const gpu::DriveResultGpu> drives) {
  if (posers_.empty()) {
    posers_.reserve(characters.size());
    for (const retarget::Character& character : characters) posers_.emplace_back(*motion_, character);
  }
  const float seconds = retarget::frame_seconds(scene_.render, frame);
  std::string line;
  for (std::size_t c = 0; c < characters.size(); ++c) {
    posers_[c].pose(seconds);
    const auto rotations = posers_[c].local_rotations();
    const auto& kind = scene_.characters.kinds[static_cast<std::size_t>(characters[c].kind)];
    const std::size_t joint_count = kind.skeleton.joints.size();
    const std::size_t drive_count = (c + 1 < layout.size() ? layout[c + 1].first_drive : drives.size()) - layout[c].first_drive;
    // Names are the user's: quoted for CSV (RFC 4180) and escaped for JSON.
    std::string quoted = "\"";
    for (const char ch : kind.name) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    quoted += '"';
    const std::string index = std::to_string(first_character_ + c);
    const std::string prefix = std::to_string(frame) + "," + index + "," + quoted + ",";
    line.clear();
    if (csv_) {
      for (std::size_t j = 0; j < joint_count; ++j) {
        line += prefix;
        line += "joint,\"";
        line += kind.skeleton.joints[j].name;
        line += '"';
        line += ',';
        append_xyz(line, joints[layout[c].first_joint + j], ',');
        line += ",,,,,";
        append_xyzw(line, rotations[j], ',');
        line += '\n';
      }
      for (std::size_t d = 0; d < drive_count; ++d) {
        const auto& r = drives[layout[c].first_drive + d];
        line += prefix;
        line += "target,";
        line += std::to_string(d);
        line += ',';
        append_xyz(line, r.target_world, ',');
        line += ',';
        line += retarget::float_text(r.error);
        line += r.clamped ? ",1," : ",0,";
        line += reach_name(r);
        line += ',';
        line += case_name(r);
        line += ",,,,\n";
      }
    } else {
      line += "{\"frame\":" + std::to_string(frame) + ",\"character\":" + index + ",\"kind\":" +
              nlohmann::json(kind.name).dump() + ",\"joints\":[";
      for (std::size_t j = 0; j < joint_count; ++j) {
        line += j ? ",[" : "[";
        append_xyz(line, joints[layout[c].first_joint + j], ',');
        line += ']';
      }
      line += "],\"rotations\":[";
      for (std::size_t j = 0; j < joint_count; ++j) {
        line += j ? ",[" : "[";
        append_xyzw(line, rotations[j], ',');
        line += ']';
      }
      line += "],\"targets\":[";
      for (std::size_t d = 0; d < drive_count; ++d) {
        const auto& r = drives[layout[c].first_drive + d];
        line += d ? ",{\"position\":[" : "{\"position\":[";
        append_xyz(line, r.target_world, ',');
        line += "],\"error\":";
        line += retarget::float_text(r.error);
        line += r.clamped ? ",\"clamped\":true" : ",\"clamped\":false";
        line += ",\"reach\":\"";
        line += reach_name(r);
        line += "\",\"case\":\"";
        line += case_name(r);
        line += "\"}";
      }
      line += "]}\n";
    }
    out_ << line;
  }
  if (!out_) engine::throw_write_failure("--dump-poses " + path_.string() + ": writing failed", errno);
}

void PoseDump::commit() {
  out_.close();
  if (!out_) engine::throw_write_failure("--dump-poses " + path_.string() + ": writing failed", errno);
  std::error_code error;
  engine::check_replaceable(path_);
  std::filesystem::rename(temporary_, path_, error);
  if (error) throw engine::OutputError("--dump-poses " + path_.string() + ": " + error.message());
  committed_ = true;
}

}  // namespace crowd::tools
