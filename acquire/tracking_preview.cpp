#include "acquire/tracking_preview.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <opencv2/imgproc.hpp>

namespace crowd::acquire {
namespace {

const cv::Scalar kMask(255, 0, 255), kCandidate(0, 230, 255), kPrediction(255, 255, 0), kMatch(0, 220, 0),
    kBridge(0, 150, 255), kTrail(40, 40, 255), kText(255, 255, 255);

std::string outcome_text(const FrameTrack& frame) {
  char text[160];
  switch (frame.state) {
    case TrackState::Matched:
      if (frame.cost)
        std::snprintf(text, sizeof(text), "frame %d: matched, cost %.2f = distance %.2f + area %.2f + colour %.2f",
                      frame.number, frame.cost->total(), frame.cost->distance, frame.cost->area, frame.cost->colour);
      else
        std::snprintf(text, sizeof(text), "frame %d: the track starts here", frame.number);
      break;
    case TrackState::Bridged: std::snprintf(text, sizeof(text), "frame %d: no match, bridged", frame.number); break;
    case TrackState::Lost: std::snprintf(text, sizeof(text), "frame %d: no match, the track is lost", frame.number); break;
    case TrackState::Untracked: std::snprintf(text, sizeof(text), "frame %d: not tracked", frame.number); break;
  }
  return text;
}

cv::Point pixel(cv::Point2d p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }

}  // namespace

cv::Mat tracking_preview(const cv::Mat& frame, const cv::Mat& foreground, const std::vector<Candidate>& candidates,
                         const TrackResult& track, int index) {
  cv::Mat out;
  frame.convertTo(out, -1, 0.6, 0.0);
  cv::Mat tint(frame.size(), frame.type(), kMask);
  cv::Mat blended;
  cv::addWeighted(out, 0.6, tint, 0.4, 0.0, blended);
  blended.copyTo(out, foreground);

  const FrameTrack& here = track.frames[static_cast<std::size_t>(index)];
  for (const Candidate& c : candidates) cv::circle(out, pixel(c.centre), static_cast<int>(std::lround(c.radius)), kCandidate, 1, cv::LINE_AA);
  if (here.predicted) {
    cv::drawMarker(out, pixel(*here.predicted), kPrediction, cv::MARKER_CROSS, 18, 2, cv::LINE_AA);
    // The 3σ ellipse of the innovation covariance: its axes along the eigenvectors.
    cv::Mat values, vectors;
    cv::eigen(cv::Mat(here.innovation), values, vectors);
    const double angle = std::atan2(vectors.at<double>(0, 1), vectors.at<double>(0, 0)) * 180.0 / CV_PI;
    const cv::Size axes(static_cast<int>(3.0 * std::sqrt(std::max(values.at<double>(0), 0.0))),
                        static_cast<int>(3.0 * std::sqrt(std::max(values.at<double>(1), 0.0))));
    cv::ellipse(out, pixel(*here.predicted), axes, angle, 0.0, 360.0, kPrediction, 1, cv::LINE_AA);
  }
  std::vector<cv::Point> trail;
  for (int i = 0; i <= index; ++i) {
    const FrameTrack& f = track.frames[static_cast<std::size_t>(i)];
    if (f.state == TrackState::Matched || f.state == TrackState::Bridged) trail.push_back(pixel(f.position));
  }
  if (trail.size() > 1) cv::polylines(out, trail, false, kTrail, 2, cv::LINE_AA);
  if (here.state == TrackState::Matched && here.chosen >= 0) {
    const Candidate& c = candidates[static_cast<std::size_t>(here.chosen)];
    cv::circle(out, pixel(c.centre), static_cast<int>(std::lround(c.radius)) + 3, kMatch, 2, cv::LINE_AA);
    cv::drawMarker(out, pixel(c.centre), kMatch, cv::MARKER_TILTED_CROSS, 10, 2, cv::LINE_AA);
  } else if (here.state == TrackState::Bridged) {
    cv::circle(out, pixel(here.position), 12, kBridge, 2, cv::LINE_AA);
  }
  cv::putText(out, outcome_text(here), {12, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.7, kText, 2, cv::LINE_AA);
  return out;
}

}  // namespace crowd::acquire
