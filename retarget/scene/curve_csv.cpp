#include "retarget/scene/curve_csv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>
#include <vector>

#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/physical_limits.h"
#include "retarget/scene/text_file.h"
#include "retarget/method/finite.h"

namespace crowd::retarget {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::size_t kMinPoints = 3;
enum Column { kX, kY, kZ, kT, kColumnCount };
constexpr std::array<std::string_view, kColumnCount> kColumnNames = {"x", "y", "z", "t"};

std::string_view trimmed(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    const std::size_t length = comma == std::string_view::npos ? std::string_view::npos : comma - begin;
    cells.push_back(trimmed(line.substr(begin, length)));
    if (comma == std::string_view::npos) return cells;
    begin = comma + 1;
  }
}

std::string shown(std::string_view cell) {
  constexpr std::size_t kMaxShown = 32;
  if (cell.empty()) return "an empty cell";
  std::string out = "\"";
  out.append(cell.substr(0, kMaxShown));
  out.append(cell.size() > kMaxShown ? "...\"" : "\"");
  return out;
}

// The lines of `text` with their 1-based numbers; '\r' before '\n' is dropped.
struct Line {
  int number;
  std::string_view text;
};
std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 1;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({number++, line});
    if (newline == std::string_view::npos) break;
    text.remove_prefix(newline + 1);
  }
  return lines;
}

class CsvReader {
 public:
  CsvReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + what);
  }

  // Column index of each of x, y, z, t in a row, or nullopt when absent.
  std::array<std::optional<std::size_t>, kColumnCount> read_header(const Line& line) const {
    std::array<std::optional<std::size_t>, kColumnCount> where;
    const auto cells = split_cells(line.text);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      std::size_t column = 0;
      while (column < kColumnCount && kColumnNames[column] != cells[c]) ++column;
      if (column == kColumnCount)
        fail(line.number, "header: unknown column " + shown(cells[c]) +
                              "; expected the column names x, y and optionally z and t (e.g. \"x,y,t\")");
      if (where[column])
        fail(line.number, "header: column \"" + std::string(cells[c]) + "\" appears twice");
      where[column] = c;
    }
    for (const Column required : {kX, kY})
      if (!where[required])
        fail(line.number, "header: missing column \"" + std::string(kColumnNames[required]) +
                              "\"; expected the column names x, y and optionally z and t (e.g. \"x,y,t\")");
    return where;
  }

  // A comment line (after its '#'): the model lines fill `model`, anything else is free text.
  void read_comment(const Line& line, std::string_view comment, StandardModel& model, int& model_line,
                    int& lengths_line) const {
    comment = trimmed(comment);
    const std::size_t colon = comment.find(':');
    if (colon == std::string_view::npos) return;
    const std::string_view key = trimmed(comment.substr(0, colon));
    const std::string_view value = trimmed(comment.substr(colon + 1));
    if (key == "model") {
      if (model_line) fail(line.number, "model: given twice (first on line " + std::to_string(model_line) + ")");
      // Lines end at LF only, so a lone CR stays in the line; in a name it would not write back.
      if (value.find('\r') != std::string_view::npos)
        fail(line.number, "model: expected SKELETON:CHAIN on one line, got a carriage return inside it");
      const std::size_t split = value.find(':');
      if (split == std::string_view::npos || split == 0 || split + 1 == value.size())
        fail(line.number, "model: expected SKELETON:CHAIN (e.g. \"arm2:arm\"), got " + shown(value));
      model.skeleton = std::string(trimmed(value.substr(0, split)));
      model.chain = std::string(trimmed(value.substr(split + 1)));
      model_line = line.number;
    } else if (key == "bone_lengths") {
      if (lengths_line) fail(line.number, "bone_lengths: given twice (first on line " + std::to_string(lengths_line) + ")");
      for (const std::string_view cell : split_cells(value)) {
        const float length = read_number(line, cell, "bone_lengths");
        if (!(length > 0.0f)) fail(line.number, "bone_lengths: expected lengths > 0, got " + float_text(length));
        model.bone_lengths.push_back(length);
      }
      lengths_line = line.number;
    }
  }

  float read_number(const Line& line, std::string_view cell, std::string_view column) const {
    std::string_view digits = cell;
    if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-') digits.remove_prefix(1);
    float value = 0.0f;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const std::string what = std::string(column) + ": expected a finite number, got " + shown(cell);
    if (error == std::errc::result_out_of_range) fail(line.number, what + " (outside float range)");
    if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value))
      fail(line.number, what);
    if (std::abs(value) > kMaxMagnitude)
      fail(line.number, std::string(column) + ": expected a number of magnitude at most " + float_text(kMaxMagnitude) +
                            ", got " + shown(cell));
    return value;
  }

 private:
  const std::string& source_;
};

}  // namespace

RawCurve parse_curve_csv(std::string_view text, const std::string& source, const CurveCsvOptions& options) {
  if (!std::isfinite(options.sample_rate) || options.sample_rate <= 0.0f)
    throw InputError(source + ": sample rate: expected a finite number of samples per second > 0, got " +
                     shown_float(options.sample_rate));
  if (text.starts_with(kByteOrderMark)) text.remove_prefix(kByteOrderMark.size());

  std::vector<Line> lines;
  for (const Line& line : split_lines(text))
    if (!trimmed(line.text).empty()) lines.push_back(line);
  const CsvReader reader(source);
  StandardModel model;
  int model_line = 0, lengths_line = 0;
  std::size_t header = 0;
  for (; header < lines.size() && trimmed(lines[header].text).starts_with('#'); ++header)
    reader.read_comment(lines[header], trimmed(lines[header].text).substr(1), model, model_line, lengths_line);
  if (lengths_line && !model_line)
    reader.fail(lengths_line, "bone_lengths: expected a \"# model: SKELETON:CHAIN\" line to go with them");
  const int after_comments = header ? lines[header - 1].number + 1 : 1;
  lines.erase(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(header));
  if (lines.empty())
    throw InputError(source + ":" + std::to_string(after_comments) +
                     ": expected a header line naming the columns (e.g. \"x,y,t\"), got " +
                     (header ? "only comments" : "an empty file"));

  const auto columns = reader.read_header(lines.front());
  std::size_t width = 0;
  for (const auto& column : columns) width += column ? 1 : 0;
  std::string names;
  for (const std::string_view cell : split_cells(lines.front().text)) {
    if (!names.empty()) names += ',';
    names.append(cell);
  }

  RawCurve curve;
  curve.dimension = columns[kZ] ? 3 : 2;
  curve.closed = options.closed;
  curve.model = std::move(model);
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const Line& line = lines[r];
    const auto cells = split_cells(line.text);
    if (cells.size() != width)
      reader.fail(line.number, "expected " + std::to_string(width) + " values (" + names + "), got " +
                                   std::to_string(cells.size()));
    glm::vec3 point(0.0f);
    for (const Column axis : {kX, kY, kZ})
      if (columns[axis]) point[axis] = reader.read_number(line, cells[*columns[axis]], kColumnNames[axis]);
    curve.points.push_back(point);
    if (columns[kT]) {
      const float time = reader.read_number(line, cells[*columns[kT]], "t");
      if (!curve.times.empty() && !(time > curve.times.back()))
        reader.fail(line.number, "t: expected a time later than the previous sample's " +
                                     float_text(curve.times.back()) + " s (times strictly increase), got " +
                                     float_text(time));
      curve.times.push_back(time);
    }
  }
  if (curve.points.size() < kMinPoints)
    throw InputError(source + ":" + std::to_string(lines.back().number) + ": expected at least " +
                     std::to_string(kMinPoints) + " samples, got " + std::to_string(curve.points.size()));
  if (!columns[kT]) {
    // i / rate in double, then rounded: exact for the usual rates, and strictly increasing as long
    // as float can tell neighbouring times apart, which is checked.
    for (std::size_t i = 0; i < curve.points.size(); ++i) {
      const float time = static_cast<float>(static_cast<double>(i) / options.sample_rate);
      const std::string sample = "t: sample " + std::to_string(i) + " at " + float_text(options.sample_rate) + " Hz ";
      if (!std::isfinite(time)) reader.fail(lines[i + 1].number, sample + "lies beyond float range; give a t column");
      if (i > 0 && !(time > curve.times.back()))
        reader.fail(lines[i + 1].number, sample + "falls on the same float time as the previous one; give a t column");
      curve.times.push_back(time);
    }
  }
  return curve;
}

RawCurve load_curve_csv(const std::filesystem::path& path, const CurveCsvOptions& options) {
  return parse_curve_csv(read_text_file(path, "curve file"), path.string(), options);
}

std::string write_curve_csv(const RawCurve& curve, std::span<const std::string> comments) {
  if (curve.dimension != 2 && curve.dimension != 3)
    throw InputError("curve CSV: dimension: expected 2 or 3, got " + std::to_string(curve.dimension));
  if (curve.times.size() != curve.points.size())
    throw InputError("curve CSV: expected one time per point, got " + std::to_string(curve.times.size()) +
                     " times for " + std::to_string(curve.points.size()) + " points");
  const auto one_line = [](std::string_view text) { return text.find_first_of("\r\n") == std::string_view::npos; };
  std::string out;
  for (const std::string& comment : comments) {
    if (!one_line(comment)) throw InputError("curve CSV: a comment must be one line");
    out += "# " + comment + '\n';
  }
  const StandardModel& model = curve.model;
  if (!model.skeleton.empty() || !model.chain.empty()) {
    if (model.skeleton.empty() || model.chain.empty() || model.skeleton.find(':') != std::string::npos ||
        !one_line(model.skeleton) || !one_line(model.chain) || trimmed(model.skeleton) != model.skeleton ||
        trimmed(model.chain) != model.chain)
      throw InputError("curve CSV: model: expected a skeleton name without ':' and a chain name, one line each, got \"" +
                       model.skeleton + ':' + model.chain + "\"");
    out += "# model: " + model.skeleton + ':' + model.chain + '\n';
    if (!model.bone_lengths.empty()) {
      out += "# bone_lengths: ";
      for (std::size_t i = 0; i < model.bone_lengths.size(); ++i) {
        if (!(model.bone_lengths[i] > 0.0f) || !std::isfinite(model.bone_lengths[i]))
          throw InputError("curve CSV: model: bone lengths must be finite and > 0");
        if (i) out += ',';
        out += float_text(model.bone_lengths[i]);
      }
      out += '\n';
    }
  } else if (!model.bone_lengths.empty()) {
    throw InputError("curve CSV: model: bone lengths need a skeleton and chain name");
  }
  const bool three_d = curve.dimension == 3;
  out += three_d ? "x,y,z,t\n" : "x,y,t\n";
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    const glm::vec3& p = curve.points[i];
    if (!finite(p) || !std::isfinite(curve.times[i]))
      throw InputError("curve CSV: sample " + std::to_string(i) + ": expected finite coordinates and time");
    out += float_text(p.x) + ',' + float_text(p.y) + ',';
    if (three_d) out += float_text(p.z) + ',';
    out += float_text(curve.times[i]) + '\n';
  }
  return out;
}

}  // namespace crowd::retarget
