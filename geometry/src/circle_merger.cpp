// Circle fusion across slices and pings.
#include "ontoplan/geometry/circle_merger.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace ontoplan::geometry {
namespace {
constexpr std::size_t sectorCount = 72;
}

const MergedCircle* CircleMerger::find(std::size_t id) const {
  return id < tracks_.size() ? &tracks_[id] : nullptr;
}

std::size_t CircleMerger::add(const CircleFit& fit, std::span<const Eigen::Vector2d> points,
                              double depth) {
  std::size_t best = tracks_.size();
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (!tracks_[t].alive) continue;
    const auto& track = tracks_[t].estimate;
    const double distance = (track.centre - fit.centre).norm();
    if (distance < options_.gate * (track.radius + fit.radius) && distance < bestDistance) {
      best = t;
      bestDistance = distance;
    }
  }
  if (best == tracks_.size()) {
    MergedCircle track;
    track.id = tracks_.size();
    track.estimate = fit;
    track.minDepth = track.maxDepth = depth;
    tracks_.push_back(track);
    sectors_.emplace_back(sectorCount);
    anchors_.push_back(fit.centre);
  }
  auto& track = tracks_[best];
  track.minDepth = std::min(track.minDepth, depth);
  track.maxDepth = std::max(track.maxDepth, depth);
  ++track.observations;
  retain(best, points);
  refit(best);
  absorbOverlaps(best);
  // The fit's points now belong to whichever track survived.
  for (std::size_t t = 0; t < tracks_.size(); ++t)
    if (tracks_[t].alive && (t == best || !tracks_[best].alive) &&
        (tracks_[t].estimate.centre - tracks_[best].estimate.centre).norm() <
            options_.gate * (tracks_[t].estimate.radius + tracks_[best].estimate.radius))
      return t;
  return best;
}

void CircleMerger::absorbOverlaps(std::size_t track) {
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      if (t == track || !tracks_[t].alive || !tracks_[track].alive) continue;
      const auto& a = tracks_[track].estimate;
      const auto& b = tracks_[t].estimate;
      if ((a.centre - b.centre).norm() >= options_.gate * (a.radius + b.radius)) continue;
      // Keep the better-established track.
      std::size_t keep = tracks_[t].observations > tracks_[track].observations ? t : track;
      std::size_t drop = keep == t ? track : t;
      for (const auto& sector : sectors_[drop]) retain(keep, sector.points);
      tracks_[keep].observations += tracks_[drop].observations;
      tracks_[keep].minDepth = std::min(tracks_[keep].minDepth, tracks_[drop].minDepth);
      tracks_[keep].maxDepth = std::max(tracks_[keep].maxDepth, tracks_[drop].maxDepth);
      tracks_[drop].alive = false;
      sectors_[drop].assign(sectorCount, Sector{});
      refit(keep);
      track = keep;
      merged = true;
    }
  }
}

void CircleMerger::retain(std::size_t track, std::span<const Eigen::Vector2d> points) {
  const Eigen::Vector2d anchor = anchors_[track];
  for (const auto& p : points) {
    double bearing = std::atan2(p.y() - anchor.y(), p.x() - anchor.x()) + std::numbers::pi;
    auto index = static_cast<std::size_t>(bearing / (2 * std::numbers::pi) * sectorCount);
    Sector& sector = sectors_[track][std::min(index, sectorCount - 1)];
    if (sector.points.size() < options_.pointsPerSector) {
      sector.points.push_back(p);
    } else {
      sector.points[sector.next] = p;
      sector.next = (sector.next + 1) % options_.pointsPerSector;
    }
  }
}

void CircleMerger::refit(std::size_t track) {
  Points2 all;
  for (const auto& sector : sectors_[track])
    all.insert(all.end(), sector.points.begin(), sector.points.end());
  CircleFitOptions fitOptions;
  fitOptions.knownRadius = options_.knownRadius;
  if (auto fit = fitCircle(all, fitOptions)) tracks_[track].estimate = *fit;
}

}  // namespace ontoplan::geometry
