#include "acquire/skeleton_path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace crowd::acquire {
namespace {

const std::array<cv::Point, 8> kRing = {cv::Point{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

class Skeleton {
 public:
  explicit Skeleton(cv::Mat pixels) : pixels_(std::move(pixels)) {}

  bool at(cv::Point p) const {
    return p.x >= 0 && p.y >= 0 && p.x < pixels_.cols && p.y < pixels_.rows && pixels_.at<uchar>(p) != 0;
  }
  void erase(cv::Point p) { pixels_.at<uchar>(p) = 0; }
  std::vector<cv::Point> neighbours(cv::Point p) const {
    std::vector<cv::Point> out;
    for (const cv::Point d : kRing)
      if (at(p + d)) out.push_back(p + d);
    return out;
  }
  std::vector<cv::Point> points() const {
    std::vector<cv::Point> out;
    cv::findNonZero(pixels_, out);
    return out;
  }

  // Removes pixels whose neighbours stay connected without them (the corners of the two-pixel
  // staircases thinning leaves on diagonals), so that every pixel left on a line has two
  // neighbours: ends have one, and only true junctions three or more.
  void remove_staircases() {
    bool changed = true;
    while (changed) {
      changed = false;
      for (const cv::Point p : points()) {
        if (neighbours(p).size() >= 2 && groups(p) == 1) {
          erase(p);
          changed = true;
        }
      }
    }
  }

  // Branches from an end to a junction shorter than `length` pixels are removed.
  void prune(int length) {
    for (int round = 0; round < 3; ++round) {
      bool changed = false;
      for (const cv::Point end : points()) {
        if (!at(end) || neighbours(end).size() != 1) continue;
        std::vector<cv::Point> branch{end};
        cv::Point previous = end, current = neighbours(end).front();
        bool junction = false;
        while (static_cast<int>(branch.size()) < length) {
          const auto next = neighbours(current);
          if (next.size() >= 3) {
            junction = true;
            break;
          }
          if (next.size() == 1) break;  // the other end: a whole stroke, not a spur
          branch.push_back(current);
          const cv::Point step = next[0] == previous ? next[1] : next[0];
          previous = current;
          current = step;
        }
        if (!junction) continue;
        for (const cv::Point p : branch) erase(p);
        changed = true;
      }
      if (!changed) return;
      remove_staircases();
    }
  }

 private:
  // Connected groups (8-adjacency) among the set neighbours of p.
  int groups(cv::Point p) const {
    std::array<bool, 8> set{};
    for (int k = 0; k < 8; ++k) set[static_cast<std::size_t>(k)] = at(p + kRing[static_cast<std::size_t>(k)]);
    std::array<int, 8> group{};
    group.fill(-1);
    int count = 0;
    for (int k = 0; k < 8; ++k) {
      if (!set[static_cast<std::size_t>(k)] || group[static_cast<std::size_t>(k)] >= 0) continue;
      std::vector<int> stack{k};
      group[static_cast<std::size_t>(k)] = count;
      while (!stack.empty()) {
        const int a = stack.back();
        stack.pop_back();
        for (int b = 0; b < 8; ++b) {
          if (!set[static_cast<std::size_t>(b)] || group[static_cast<std::size_t>(b)] >= 0) continue;
          const cv::Point d = kRing[static_cast<std::size_t>(a)] - kRing[static_cast<std::size_t>(b)];
          if (std::abs(d.x) <= 1 && std::abs(d.y) <= 1) {
            group[static_cast<std::size_t>(b)] = count;
            stack.push_back(b);
          }
        }
      }
      ++count;
    }
    return count;
  }

  cv::Mat pixels_;
};


// How far along a run its direction at a junction is measured.
constexpr std::size_t kDirectionReach = 8;

// A run of pixels between two junctions (or a stroke end, -1), in order from `from` to `to`.
// A loop without any junction has from = to = -2 and its pixels in order around it.
struct Run {
  std::vector<cv::Point> pixels;
  int from = -1, to = -1;
};

struct Graph {
  std::vector<cv::Point2d> junctions;  // centres
  std::vector<Run> runs;
  cv::Mat run_of;                      // CV_32S: the run each pixel is on, -1 for junction pixels
  cv::Mat index_in_run;                // CV_32S
};

int find_root(std::vector<int>& parent, int a) {
  while (parent[static_cast<std::size_t>(a)] != a) a = parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
  return a;
}

Graph read_graph(const Skeleton& skeleton, cv::Size size, std::size_t merge_length) {
  const std::vector<cv::Point> pixels = skeleton.points();
  cv::Mat junction = cv::Mat::zeros(size, CV_8UC1);
  for (const cv::Point p : pixels)
    if (skeleton.neighbours(p).size() >= 3) junction.at<uchar>(p) = 255;
  cv::Mat group;
  const int groups = cv::connectedComponents(junction, group, 8, CV_32S) - 1;  // label 0: not a junction
  cv::Mat consumed = cv::Mat::zeros(size, CV_8UC1);
  const auto group_of = [&](cv::Point p) { return group.at<int>(p) - 1; };
  const auto is_junction = [&](cv::Point p) { return junction.at<uchar>(p) != 0; };

  std::vector<Run> runs;
  // From `first` (next to the junction group `from`, or a stroke end when from is -1) along
  // line pixels until a junction or an end.
  const auto trace = [&](cv::Point first, int from) {
    Run run;
    run.from = from;
    cv::Point current = first;
    while (true) {
      run.pixels.push_back(current);
      consumed.at<uchar>(current) = 255;
      std::optional<cv::Point> next;
      std::optional<int> arrives;
      bool touches_start = false;
      for (const cv::Point q : skeleton.neighbours(current)) {
        if (is_junction(q)) {
          // The group it started from does not end it at its first pixel...
          if (run.pixels.size() == 1 && group_of(q) == from) touches_start = true;
          else arrives = group_of(q);
        } else if (!consumed.at<uchar>(q)) {
          next = q;
        }
      }
      // ...unless there is nowhere else to go: a pixel on the rim of its own junction.
      if (!arrives && !next && touches_start) arrives = from;
      if (arrives && !next) {
        run.to = *arrives;
        return run;
      }
      if (!next) {
        run.to = -1;
        return run;
      }
      current = *next;
    }
  };
  for (const cv::Point p : pixels) {
    if (!is_junction(p)) continue;
    for (const cv::Point q : skeleton.neighbours(p))
      if (!is_junction(q) && !consumed.at<uchar>(q)) runs.push_back(trace(q, group_of(p)));
  }
  for (const cv::Point p : pixels)
    if (!is_junction(p) && !consumed.at<uchar>(p) && skeleton.neighbours(p).size() <= 1) runs.push_back(trace(p, -1));
  for (const cv::Point p : pixels)
    if (!is_junction(p) && !consumed.at<uchar>(p)) {
      Run loop = trace(p, -2);
      loop.from = loop.to = -2;
      runs.push_back(loop);
    }
  // Runs that leave a group and come back at once (two pixels of one group) are no runs at all.
  // Two groups joined by a short run are one junction.
  // A merged junction stays small (no wider than twice the merge length), so that the crossings
  // of a hatching do not chain into one junction across the whole drawing.
  std::vector<int> parent(static_cast<std::size_t>(groups));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<cv::Rect> extent(static_cast<std::size_t>(groups));
  for (const cv::Point p : pixels)
    if (is_junction(p)) {
      cv::Rect& box = extent[static_cast<std::size_t>(group_of(p))];
      box = box.area() == 0 ? cv::Rect(p, cv::Size(1, 1)) : (box | cv::Rect(p, cv::Size(1, 1)));
    }
  std::vector<Run> kept;
  for (Run& run : runs) {
    if (run.from >= 0 && run.to >= 0 && run.pixels.size() <= merge_length) {
      const int a = find_root(parent, run.from), b = find_root(parent, run.to);
      const cv::Rect both = extent[static_cast<std::size_t>(a)] | extent[static_cast<std::size_t>(b)];
      if (a == b || std::hypot(both.width, both.height) <= 2.0 * static_cast<double>(merge_length)) {
        parent[static_cast<std::size_t>(a)] = b;
        extent[static_cast<std::size_t>(b)] = both;
        for (const cv::Point p : run.pixels) junction.at<uchar>(p) = 255, group.at<int>(p) = run.to + 1;
        continue;
      }
    }
    kept.push_back(std::move(run));
  }
  Graph graph;
  std::vector<int> number(static_cast<std::size_t>(groups), -1);
  std::vector<cv::Point2d> sums;
  std::vector<int> counts;
  for (const cv::Point p : pixels) {
    if (!is_junction(p)) continue;
    const int root = find_root(parent, group_of(p));
    if (number[static_cast<std::size_t>(root)] < 0) {
      number[static_cast<std::size_t>(root)] = static_cast<int>(sums.size());
      sums.emplace_back(0.0, 0.0);
      counts.push_back(0);
    }
    sums[static_cast<std::size_t>(number[static_cast<std::size_t>(root)])] += cv::Point2d(p);
    ++counts[static_cast<std::size_t>(number[static_cast<std::size_t>(root)])];
  }
  for (std::size_t i = 0; i < sums.size(); ++i) graph.junctions.push_back(sums[i] / counts[i]);
  graph.run_of = cv::Mat(size, CV_32S, cv::Scalar(-1));
  graph.index_in_run = cv::Mat(size, CV_32S, cv::Scalar(-1));
  for (Run& run : kept) {
    if (run.from >= 0) run.from = number[static_cast<std::size_t>(find_root(parent, run.from))];
    if (run.to >= 0) run.to = number[static_cast<std::size_t>(find_root(parent, run.to))];
    const int r = static_cast<int>(graph.runs.size());
    for (std::size_t i = 0; i < run.pixels.size(); ++i) {
      graph.run_of.at<int>(run.pixels[i]) = r;
      graph.index_in_run.at<int>(run.pixels[i]) = static_cast<int>(i);
    }
    graph.runs.push_back(std::move(run));
  }
  return graph;
}

// One way along a run: forward from `from` to `to`, or backward.
struct Way {
  int run = -1;
  bool forward = true;
};

cv::Point2d unit(cv::Point2d v) {
  const double n = cv::norm(v);
  return n > 0.0 ? v / n : v;
}

// The direction a way leaves its junction in, and arrives at its far junction in.
cv::Point2d leaving(const Graph& g, Way way, cv::Point2d junction) {
  const auto& p = g.runs[static_cast<std::size_t>(way.run)].pixels;
  const std::size_t k = std::min(kDirectionReach, p.size() - 1);
  return unit(cv::Point2d(way.forward ? p[k] : p[p.size() - 1 - k]) - junction);
}
cv::Point2d arriving(const Graph& g, Way way, cv::Point2d junction) {
  const auto& p = g.runs[static_cast<std::size_t>(way.run)].pixels;
  const std::size_t k = std::min(kDirectionReach, p.size() - 1);
  return unit(junction - cv::Point2d(way.forward ? p[p.size() - 1 - k] : p[k]));
}

void append(std::vector<cv::Point>& path, const std::vector<cv::Point>& pixels, std::size_t from, std::size_t to_exclusive,
            bool forward) {
  if (forward)
    for (std::size_t i = from; i < to_exclusive; ++i) path.push_back(pixels[i]);
  else
    for (std::size_t i = to_exclusive; i-- > from;) path.push_back(pixels[i]);
}

}  // namespace

SkeletonPath order_skeleton(const cv::Mat& input, int spur_length, int merge_length) {
  Skeleton skeleton(input.clone());
  skeleton.remove_staircases();
  skeleton.prune(spur_length);
  SkeletonPath result;
  const std::vector<cv::Point> pixels = skeleton.points();
  result.skeleton_pixels = static_cast<int>(pixels.size());
  if (pixels.empty()) return result;
  const Graph g = read_graph(skeleton, input.size(), static_cast<std::size_t>(std::max(merge_length, 0)));
  if (g.runs.empty()) return result;  // nothing but a junction blob

  // Where to start: the stroke end with the smallest x, else (closed) the leftmost run pixel.
  std::optional<cv::Point> start;
  for (const Run& run : g.runs)
    for (const cv::Point end : {run.pixels.front(), run.pixels.back()}) {
      const bool is_end = (end == run.pixels.front() && run.from == -1) || (end == run.pixels.back() && run.to == -1);
      if (is_end && (!start || end.x < start->x || (end.x == start->x && end.y > start->y))) start = end;
    }
  result.closed = !start;
  if (!start)
    for (const Run& run : g.runs)
      for (const cv::Point p : run.pixels)
        if (!start || p.x < start->x || (p.x == start->x && p.y > start->y)) start = p;
  const int first_run = g.run_of.at<int>(*start);
  const auto& first_pixels = g.runs[static_cast<std::size_t>(first_run)].pixels;
  const auto at = static_cast<std::size_t>(g.index_in_run.at<int>(*start));

  std::vector<bool> used(g.runs.size(), false);
  used[static_cast<std::size_t>(first_run)] = true;
  std::vector<cv::Point>& path = result.pixels;
  const Run& first = g.runs[static_cast<std::size_t>(first_run)];
  if (first.from == -2) {
    // A loop without junctions: round it from the start, heading down the image first.
    const std::size_t n = first_pixels.size();
    const bool forward = first_pixels[(at + 1) % n].y >= first_pixels[(at + n - 1) % n].y;
    for (std::size_t i = 0; i < n; ++i) path.push_back(first_pixels[forward ? (at + i) % n : (at + n - i) % n]);
  } else {
    // Which way first: an end leads on into its run; a closed start heads down the image.
    bool forward = true;
    if (result.closed) {
      const cv::Point ahead = first_pixels[std::min(at + 1, first_pixels.size() - 1)];
      const cv::Point behind = first_pixels[at == 0 ? 0 : at - 1];
      forward = ahead.y >= behind.y;
    } else {
      // The start is a stroke end: walk away from it.
      forward = first.from == -1 && at == 0;
    }
    if (forward) append(path, first_pixels, at, first_pixels.size(), true);
    else append(path, first_pixels, 0, at + 1, false);
    const bool first_forward = forward;
    Way way{first_run, forward};
    while (true) {
      const Run& run = g.runs[static_cast<std::size_t>(way.run)];
      const int junction = way.forward ? run.to : run.from;
      if (junction < 0) break;  // a stroke end
      const cv::Point2d centre = g.junctions[static_cast<std::size_t>(junction)];
      const cv::Point2d heading = arriving(g, way, centre);
      // The ways on from here: every end of an unused run at this junction, and (closed) the
      // part of the first run not walked yet, which leads back to the start.
      double best = -std::numeric_limits<double>::infinity();
      std::optional<Way> chosen;
      bool closing = false;
      for (int r = 0; r < static_cast<int>(g.runs.size()); ++r) {
        const Run& candidate = g.runs[static_cast<std::size_t>(r)];
        const bool returning = r == first_run && result.closed;
        if (used[static_cast<std::size_t>(r)] && !returning) continue;
        for (const bool forward_way : {true, false}) {
          if ((forward_way ? candidate.from : candidate.to) != junction) continue;
          if (returning && forward_way != first_forward) continue;
          const double straight = heading.dot(leaving(g, {r, forward_way}, centre));
          if (straight > best) {
            best = straight;
            chosen = Way{r, forward_way};
            closing = returning;
          }
        }
      }
      if (!chosen) break;
      const auto& next = g.runs[static_cast<std::size_t>(chosen->run)].pixels;
      if (closing) {
        // The first run's other part: from this junction back up to the start, not including it.
        if (chosen->forward) append(path, next, 0, at, true);
        else append(path, next, at + 1, next.size(), false);
        break;
      }
      used[static_cast<std::size_t>(chosen->run)] = true;
      append(path, next, 0, next.size(), chosen->forward);
      way = *chosen;
    }
  }
  if (result.closed) {
    // Counter-clockwise with y up means a negative shoelace area in image coordinates (y down).
    double area = 0.0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const cv::Point p = path[i], q = path[(i + 1) % path.size()];
      area += static_cast<double>(p.x) * q.y - static_cast<double>(q.x) * p.y;
    }
    if (area > 0.0) std::reverse(path.begin() + 1, path.end());
  }
  return result;
}

}  // namespace crowd::acquire
