// The perception bridge from geometry to the knowledge base.
#include "ontoplan/sim/perception.hpp"

#include <cmath>
#include <numbers>

#include "kb_access.hpp"
#include "ontoplan/geometry/slice_segmentation.hpp"

namespace ontoplan::sim {
namespace {
constexpr double kVehicleRadius = 0.5;
/// A derived waypoint that moved this far (its circle's estimate moved) gets a new vertex.
constexpr double kMoveTolerance = 0.3;
double round2(double v) {
  return std::round(v * 100) / 100;
}
}  // namespace

Perception::Perception(const Scenario& scenario, kb::Store& store, unsigned seed)
    : scenario_(scenario), store_(store), world_({0.1, scenario.sonarRange}) {
  geometry::RoadmapOptions options;
  // The vehicles travel in the horizontal layer of the travel depth.
  options.bounds.min =
      Eigen::Vector3d(scenario.siteMin.x(), scenario.siteMin.y(), scenario.travelDepth);
  options.bounds.max =
      Eigen::Vector3d(scenario.siteMax.x(), scenario.siteMax.y(), scenario.travelDepth);
  options.vehicleRadius = kVehicleRadius;
  options.neighbours = 8;
  options.maxEdgeLength = 15;
  options.seed = seed;
  roadmap_ = std::make_unique<geometry::Roadmap>(world_, options);
}

Perception::~Perception() = default;

std::optional<kb::TermId> Perception::addNamedVertex(kb::Transaction& tx, const std::string& name,
                                                     const Eigen::Vector3d& position,
                                                     const Eigen::Vector3d& asserted) {
  detail::KbAccess kb(store_);
  const auto added = roadmap_->addStrategicWaypoints(std::vector<Eigen::Vector3d>{position});
  if (added.empty()) return std::nullopt;
  const kb::TermId node = kb.mission(name);
  assertWaypoint(tx, node, name, asserted);
  nameVertex(name, added.front(), node);
  return node;
}

void Perception::assertWaypoint(kb::Transaction& tx, kb::TermId node, const std::string& name,
                                const Eigen::Vector3d& position) {
  detail::KbAccess kb(store_);
  tx.add({node, kb.type(), kb.auv("Waypoint")});
  tx.add({node, kb.label(), kb.text(name)});
  assertPosition(tx, node, position);
}

void Perception::nameVertex(const std::string& name, std::size_t vertex, kb::TermId node) {
  if (auto old = byName_.find(name); old != byName_.end()) nodeOf_.erase(old->second);
  byName_[name] = vertex;
  nodeOf_[vertex] = node;
  names_[node] = name;
}

void Perception::addStartWaypoint(const std::string& name, const Eigen::Vector3d& position) {
  auto tx = store_.begin();
  if (addNamedVertex(tx, name, position, position)) tx.commit();
}

bool Perception::addWaypointAt(const std::string& name, const Eigen::Vector3d& position) {
  auto tx = store_.begin();
  if (!addNamedVertex(tx, name, position, position.unaryExpr(&round2))) return false;
  ++roadmapChanges_;
  syncEdges(tx);
  tx.commit();
  return true;
}

void Perception::buildRoadmap() {
  detail::KbAccess kb(store_);
  roadmap_->grow(roadmap_->waypoints().size() + scenario_.roadmapVertices, 10);
  auto tx = store_.begin();
  for (std::size_t i = 0; i < roadmap_->waypoints().size(); ++i) {
    if (nodeOf_.count(i) || roadmap_->waypoints()[i].strategic) continue;
    const std::string name = "wp" + std::to_string(i);
    const kb::TermId node = kb.mission(name);
    const auto& p = roadmap_->waypoints()[i].position;
    tx.add({node, kb.type(), kb.auv("Waypoint")});
    tx.add({node, kb.label(), kb.text(name)});
    assertPosition(tx, node, p.unaryExpr(&round2));
    byName_[name] = i;
    nodeOf_[i] = node;
    names_[node] = name;  // the edges below are named before this transaction labels it
  }
  syncEdges(tx);
  tx.commit();
}

void Perception::assertPosition(kb::Transaction& tx, kb::TermId node, const Eigen::Vector3d& p) {
  detail::KbAccess kb(store_);
  replaceNumber(tx, node, kb.auv("x"), p.x());
  replaceNumber(tx, node, kb.auv("y"), p.y());
  replaceNumber(tx, node, kb.auv("z"), p.z());
}

void Perception::replaceNumber(kb::Transaction& tx, kb::TermId s, kb::TermId p, double v) {
  detail::KbAccess kb(store_);
  const kb::TermId value = kb.number(v);
  bool present = false;
  for (const auto& t : kb.asserted(s, p)) {
    if (t.o == value)
      present = true;
    else
      tx.remove(t);
  }
  if (!present) tx.add({s, p, value});
}

PingSummary Perception::ingest(const std::vector<SonarSlice>& slices) {
  PingSummary summary;
  geometry::SegmentationOptions segmentation;
  segmentation.maxRadius = 5;
  for (std::size_t k = 0; k < slices.size(); ++k) {
    const auto& slice = slices[k];
    summary.returns += slice.hits.size();
    // The map takes every return, and the free space of one empty ray in 32 of the middle
    // slice only: OctoMap's cost is in the long empty rays, and unknown space already counts
    // as free for motion.
    std::vector<Eigen::Vector3d> misses;
    if (k == slices.size() / 2)
      for (std::size_t i = 0; i < slice.misses.size(); i += 32) misses.push_back(slice.misses[i]);
    world_.insertScan(slice.origin, slice.hits, misses);
    segmentation.origin = slice.origin.head<2>();
    for (const auto& candidate : geometry::segmentCircles(slice.points, segmentation)) {
      std::vector<Eigen::Vector2d> points;
      for (auto i : candidate.indices) points.push_back(slice.points[i]);
      const auto track = merger_.add(candidate.fit, points, slice.origin.z());
      sliceDepths_[track].insert(std::lround(slice.origin.z() * 100));
      for (const auto& other : merger_.tracks())  // a merged track's depths join the survivor
        if (!other.alive && sliceDepths_.count(other.id)) {
          sliceDepths_[track].insert(sliceDepths_[other.id].begin(), sliceDepths_[other.id].end());
          sliceDepths_.erase(other.id);
        }
    }
  }
  // Three commits, each on what the reasoner derived from the one before: the circles (their
  // inspection points and strategic waypoints follow), the roadmap at those places with its
  // edges (the views follow), and the views the map shows occluded. They persist as one: a
  // store on disk holds a ping entirely or not at all.
  kb::CommitGroup ping(store_);
  {
    auto tx = store_.begin();
    syncCircles(tx);
    tx.commit();
  }
  {
    auto tx = store_.begin();
    syncWaypoints(tx);
    const auto report = roadmap_->revalidate(world_.takeChanges());
    summary.edgesInvalidated = report.invalidatedEdges.size();
    syncEdges(tx);
    tx.commit();
  }
  summary.blockedViews = syncViews();
  ping.close();
  summary.circles = merger_.tracks().size();
  summary.waypoints = byName_.size();
  summary.edges = edges_.size();
  summary.revision = store_.revision();
  return summary;
}

void Perception::syncCircles(kb::Transaction& tx) {
  detail::KbAccess kb(store_);
  for (const auto& track : merger_.tracks()) {
    const auto& e = track.estimate;
    // Merged into another track, or part of a larger structure: no circle (any more).
    if (!track.alive || attachedToStructure(e)) {
      const kb::TermId node = kb.mission("c" + std::to_string(track.id));
      auto cursor = store_.graph(kb::Graph::Asserted).match({node, kb::kAny, kb::kAny});
      for (kb::Triple t; cursor.next(t);) tx.remove(t);
      continue;
    }
    if (e.radius < 0.1 || e.radius > 5 || e.arcAngle < 20 * std::numbers::pi / 180) continue;
    const std::string name = "c" + std::to_string(track.id);
    const kb::TermId node = kb.mission(name);
    tx.add({node, kb.type(), kb.auv("Circle")});
    tx.add({node, kb.label(), kb.text(name)});
    replaceNumber(tx, node, kb.auv("x"), round2(e.centre.x()));
    replaceNumber(tx, node, kb.auv("y"), round2(e.centre.y()));
    replaceNumber(tx, node, kb.auv("z"), scenario_.travelDepth);
    replaceNumber(tx, node, kb.auv("radius"), round2(e.radius));
    replaceNumber(tx, node, kb.auv("arcSeen"), std::round(e.arcAngle * 180 / std::numbers::pi));
    replaceNumber(tx, node, kb.auv("slicesSeen"),
                  static_cast<double>(sliceDepths_[track.id].size()));
  }
}

bool Perception::attachedToStructure(const geometry::CircleFit& e) const {
  // A free-standing cylinder has open water round its outline; the end of a wall, a corner or
  // a bollard on a quay has the rest of the structure there: look from 0.35 m to 0.85 m
  // outside the outline, at the travel depth where the circle was seen.
  return !world_.isRingFree(e.centre, e.radius + 0.35, e.radius + 0.85, scenario_.travelDepth);
}

void Perception::syncWaypoints(kb::Transaction& tx) {
  detail::KbAccess kb(store_);
  // Derived places to be: strategic waypoints (the ontology's), and a viewing waypoint at each
  // inspection point (where observing it sees all of it).
  struct Wanted {
    std::string name;
    kb::TermId node;
    Eigen::Vector3d position;
    bool create;
  };
  std::vector<Wanted> wanted;
  for (auto n : kb.subjects(kb.type(), kb.auv("StrategicWaypoint")))
    if (auto p = kb.position(n)) wanted.push_back({kb.labelOf(n), n, *p, false});
  for (auto n : kb.subjects(kb.type(), kb.auv("InspectionPoint")))
    if (auto p = kb.position(n)) {
      const std::string name = kb.labelOf(n) + "_v";
      wanted.push_back({name, kb.mission(name), *p, true});
    }
  for (const auto& w : wanted) {
    auto it = byName_.find(w.name);
    if (it != byName_.end() &&
        (roadmap_->waypoints()[it->second].position - w.position).norm() < kMoveTolerance)
      continue;
    const auto added = roadmap_->addStrategicWaypoints(std::vector<Eigen::Vector3d>{w.position});
    if (added.empty()) {  // not a free place (yet): no vertex
      if (it != byName_.end()) {
        nodeOf_.erase(it->second);
        byName_.erase(it);
      }
      continue;
    }
    nameVertex(w.name, added.front(), w.node);
    ++roadmapChanges_;
    if (w.create) assertWaypoint(tx, w.node, w.name, w.position.unaryExpr(&round2));
  }
}

std::string Perception::nameOf(kb::TermId waypoint) const {
  auto it = names_.find(waypoint);
  return it != names_.end() ? it->second : detail::KbAccess(store_).labelOf(waypoint);
}

void Perception::syncEdges(kb::Transaction& tx) {
  detail::KbAccess kb(store_);
  std::set<std::pair<kb::TermId, kb::TermId>> now;
  for (const auto& e : roadmap_->edges()) {
    if (!e.valid) continue;
    auto a = nodeOf_.find(e.a), b = nodeOf_.find(e.b);
    if (a == nodeOf_.end() || b == nodeOf_.end() || a->second == b->second) continue;
    now.insert({a->second, b->second});
    if (edges_.count({a->second, b->second})) continue;
    ++roadmapChanges_;
    const kb::TermId edge = kb.mission("e_" + nameOf(a->second) + "_" + nameOf(b->second));
    tx.add({edge, kb.type(), kb.auv("Edge")});
    tx.add({edge, kb.auv("edgeFrom"), a->second});
    tx.add({edge, kb.auv("edgeTo"), b->second});
    tx.add({edge, kb.auv("length"), kb.number(std::max(0.01, round2(e.length)))});
  }
  for (const auto& [a, b] : edges_) {
    if (now.count({a, b})) continue;
    ++roadmapChanges_;
    const kb::TermId edge = kb.mission("e_" + nameOf(a) + "_" + nameOf(b));
    tx.remove({edge, kb.type(), kb.auv("Edge")});
    tx.remove({edge, kb.auv("edgeFrom"), a});
    tx.remove({edge, kb.auv("edgeTo"), b});
    for (const auto& t : kb.asserted(edge, kb.auv("length"))) tx.remove(t);
  }
  edges_ = std::move(now);
}

std::size_t Perception::syncViews() {
  detail::KbAccess kb(store_);
  // The ontology proposes views by distance; the world model says which are occluded.
  std::set<std::pair<kb::TermId, kb::TermId>> blocked;
  const auto check = [&](kb::TermId w, kb::TermId target, double tolerance) {
    auto from = kb.position(w), to = kb.position(target);
    if (from && to && !world_.isVisible(*from, *to, tolerance)) blocked.insert({w, target});
  };
  auto cursor = store_.match({kb::kAny, kb.auv("canInspect"), kb::kAny});
  std::vector<kb::Triple> views;
  for (kb::Triple t; cursor.next(t);) views.push_back(t);
  // A pillar is seen when its outline is (its radius short of the centre); a point, at itself.
  const auto tolerance = [&](kb::TermId target) {
    return kb.numberOf(target, kb.auv("radius")).value_or(0) + 0.3;
  };
  for (const auto& t : views) check(t.s, t.o, tolerance(t.o));
  auto pillarCursor = store_.match({kb::kAny, kb.auv("canObservePillar"), kb::kAny});
  std::vector<kb::Triple> pillarViews;
  for (kb::Triple t; pillarCursor.next(t);) pillarViews.push_back(t);
  for (const auto& t : pillarViews) check(t.s, t.o, tolerance(t.o));
  // Blocked pairs stay blocked until seen clear: a retracted view is not re-proposed here, so
  // re-check the ones asserted before.
  for (const auto& pair : blocked_)
    if (!blocked.count(pair)) check(pair.first, pair.second, tolerance(pair.second));
  auto tx = store_.begin();
  const kb::TermId property = kb.auv("blockedView");
  for (const auto& pair : blocked)
    if (!blocked_.count(pair)) tx.add({pair.first, property, pair.second});
  for (const auto& pair : blocked_)
    if (!blocked.count(pair)) tx.remove({pair.first, property, pair.second});
  tx.commit();
  blocked_ = std::move(blocked);
  return blocked_.size();
}

std::optional<Eigen::Vector3d> Perception::waypointPosition(const std::string& name) const {
  auto it = byName_.find(name);
  if (it == byName_.end()) return std::nullopt;
  return roadmap_->waypoints()[it->second].position;
}

}  // namespace ontoplan::sim

namespace ontoplan::sim {

std::optional<kb::TermId> Perception::waypointNode(const std::string& name) const {
  auto it = byName_.find(name);
  if (it == byName_.end()) return std::nullopt;
  auto node = nodeOf_.find(it->second);
  if (node == nodeOf_.end()) return std::nullopt;
  return node->second;
}

bool Perception::hasAnyEdge(kb::TermId waypoint) const {
  auto out = edges_.lower_bound({waypoint, 0});
  if (out != edges_.end() && out->first == waypoint) return true;
  for (const auto& [from, to] : edges_)
    if (to == waypoint) return true;
  return false;
}

bool Perception::hasEdge(const std::string& a, const std::string& b) const {
  const auto from = waypointNode(a), to = waypointNode(b);
  return from && to && (edges_.count({*from, *to}) || edges_.count({*to, *from}));
}

}  // namespace ontoplan::sim
