// The roadmap over OMPL's PRM; the only translation unit that includes OMPL.
#include "ontoplan/geometry/roadmap.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <numbers>

#include "segment_buckets.hpp"

namespace ontoplan::geometry {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace {

Eigen::Vector3d position(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return Eigen::Vector3d(s->values[0], s->values[1], s->values[2]);
}

/// Uniform sampling with its own seed, so that a roadmap does not depend on what else the
/// process sampled before.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// An edge is valid when the vehicle's sphere swept along it stays clear in the world model.
class SweptSphereValidator : public ob::MotionValidator {
 public:
  SweptSphereValidator(const ob::SpaceInformationPtr& si, const WorldModel& world,
                       const RoadmapOptions& options)
      : ob::MotionValidator(si), world_(world), options_(options) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Eigen::Vector3d a = position(s1), b = position(s2);
    if (options_.maxEdgeLength > 0 && (b - a).norm() > options_.maxEdgeLength) return false;
    const bool ok = world_.isEdgeFree(a, b, options_.vehicleRadius);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    if (checkMotion(s1, s2)) return true;
    // The last free point along the edge, at the map's resolution.
    const Eigen::Vector3d a = position(s1), b = position(s2);
    const double length = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / world_.resolution())));
    double t = 0;
    for (int i = 1; i <= steps; ++i) {
      const double u = static_cast<double>(i) / steps;
      if (!world_.isEdgeFree(a, a + u * (b - a), options_.vehicleRadius)) break;
      t = u;
    }
    if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
    lastValid.second = t;
    return false;
  }

 private:
  const WorldModel& world_;
  const RoadmapOptions& options_;
};

/// PRM whose milestone insertion is public, for strategic waypoints.
class WaypointPrm : public og::PRM {
 public:
  using og::PRM::addMilestone;
  using og::PRM::PRM;
};

}  // namespace

struct Roadmap::Prm {
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  std::shared_ptr<WaypointPrm> planner;
  /// Where each waypoint and edge is, by 2 m cubes, for re-validation.
  detail::SegmentBuckets waypointBuckets{2.0, 0}, edgeBuckets{2.0, 0};
};

Roadmap::Roadmap(const WorldModel& world, RoadmapOptions options)
    : world_(world), options_(options), prm_(std::make_unique<Prm>()) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const double reach = options_.vehicleRadius + 0.5 * std::sqrt(3.0) * world_.resolution();
  prm_->waypointBuckets = detail::SegmentBuckets(2.0, reach);
  prm_->edgeBuckets = detail::SegmentBuckets(2.0, reach);
  prm_->space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(static_cast<unsigned>(i), options_.bounds.min(i));
    bounds.setHigh(static_cast<unsigned>(i),
                   std::max(options_.bounds.max(i), options_.bounds.min(i) + 1e-6));
  }
  prm_->space->setBounds(bounds);
  const unsigned seed = options_.seed ? options_.seed : 1;
  prm_->space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* space) { return std::make_shared<SeededSampler>(space, seed); });
  prm_->si = std::make_shared<ob::SpaceInformation>(prm_->space);
  const WorldModel& w = world_;
  const double radius = options_.vehicleRadius;
  auto space = prm_->space;
  prm_->si->setStateValidityChecker([&w, radius, space](const ob::State* s) {
    return space->satisfiesBounds(s) && w.isSphereFree(position(s), radius);
  });
  prm_->si->setMotionValidator(std::make_shared<SweptSphereValidator>(prm_->si, world_, options_));
  prm_->si->setup();
  prm_->planner = std::make_shared<WaypointPrm>(prm_->si);
  prm_->planner->setMaxNearestNeighbors(options_.neighbours);
  prm_->planner->setProblemDefinition(std::make_shared<ob::ProblemDefinition>(prm_->si));
  prm_->planner->setup();
}

Roadmap::~Roadmap() = default;

void Roadmap::grow(std::size_t vertexCount, double timeLimitSeconds) {
  auto& planner = *prm_->planner;
  if (planner.milestoneCount() >= vertexCount) return;
  const auto enough = ob::PlannerTerminationCondition(
      [&planner, vertexCount] { return planner.milestoneCount() >= vertexCount; });
  planner.growRoadmap(ob::plannerOrTerminationCondition(
      enough, ob::timedPlannerTerminationCondition(timeLimitSeconds)));
  sync();
}

std::vector<std::size_t> Roadmap::addStrategicWaypoints(
    std::span<const Eigen::Vector3d> candidates) {
  std::vector<std::size_t> added;
  auto& si = *prm_->si;
  for (const auto& c : candidates) {
    if (!c.allFinite()) continue;
    ob::State* state = si.allocState();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 3; ++i) values[i] = c(i);
    if (!si.isValid(state)) {
      si.freeState(state);
      continue;
    }
    prm_->planner->addMilestone(state);  // takes ownership
    sync();
    waypoints_.back().strategic = true;
    added.push_back(waypoints_.size() - 1);
  }
  return added;
}

std::vector<Eigen::Vector3d> Roadmap::ring(const Eigen::Vector2d& centre, double distance, double z,
                                           std::size_t count) {
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < count; ++i) {
    const double angle = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(count);
    points.emplace_back(centre.x() + distance * std::cos(angle),
                        centre.y() + distance * std::sin(angle), z);
  }
  return points;
}

void Roadmap::sync() {
  const auto& graph = prm_->planner->getRoadmap();
  const auto states = boost::get(og::PRM::vertex_state_t(), graph);
  for (auto v = waypoints_.size(); v < boost::num_vertices(graph); ++v) {
    Waypoint w;
    w.position = position(states[v]);
    prm_->waypointBuckets.add(v, w.position, w.position);
    waypoints_.push_back(w);
    incidence_.emplace_back();
  }
  std::size_t index = 0;
  for (auto [it, end] = boost::edges(graph); it != end; ++it, ++index) {
    if (index < syncedEdges_) continue;
    RoadmapEdge e;
    e.a = std::min(boost::source(*it, graph), boost::target(*it, graph));
    e.b = std::max(boost::source(*it, graph), boost::target(*it, graph));
    e.length = (waypoints_[e.b].position - waypoints_[e.a].position).norm();
    incidence_[e.a].push_back(edges_.size());
    incidence_[e.b].push_back(edges_.size());
    prm_->edgeBuckets.add(edges_.size(), waypoints_[e.a].position, waypoints_[e.b].position);
    edges_.push_back(e);
  }
  syncedEdges_ = index;
}

void Roadmap::check(std::size_t waypoint, RevalidationReport& report) {
  ++report.checkedWaypoints;
  auto& w = waypoints_[waypoint];
  const bool valid = world_.isSphereFree(w.position, options_.vehicleRadius);
  if (valid != w.valid)
    (valid ? report.restoredWaypoints : report.invalidatedWaypoints).push_back(waypoint);
  w.valid = valid;
}

void Roadmap::checkEdge(std::size_t edge, RevalidationReport& report) {
  ++report.checkedEdges;
  auto& e = edges_[edge];
  const bool valid =
      world_.isEdgeFree(waypoints_[e.a].position, waypoints_[e.b].position, options_.vehicleRadius);
  if (valid != e.valid) (valid ? report.restoredEdges : report.invalidatedEdges).push_back(edge);
  e.valid = valid;
}

RevalidationReport Roadmap::revalidate(const MapChanges& changes) {
  RevalidationReport report;
  if (changes.empty()) return report;
  // Candidates from the coarse cubes the changed cells fall in, then the exact test against
  // the changed cells; only those within reach are re-checked against the map.
  VoxelIndex changed(changes.cellSize > 0 ? changes.cellSize : world_.resolution(), 1.0);
  for (const auto& c : changes.cells) changed.insert(c);
  const double reach = options_.vehicleRadius + 0.5 * std::sqrt(3.0) * world_.resolution();
  for (auto i : prm_->waypointBuckets.near(changes.cells))
    if (changed.anyWithin(waypoints_[i].position, reach)) check(i, report);
  for (auto i : prm_->edgeBuckets.near(changes.cells)) {
    const auto& e = edges_[i];
    if (changed.anyNearSegment(waypoints_[e.a].position, waypoints_[e.b].position, reach))
      checkEdge(i, report);
  }
  return report;
}

RevalidationReport Roadmap::revalidateAll() {
  RevalidationReport report;
  for (std::size_t i = 0; i < waypoints_.size(); ++i) check(i, report);
  for (std::size_t i = 0; i < edges_.size(); ++i) checkEdge(i, report);
  return report;
}

}  // namespace ontoplan::geometry
