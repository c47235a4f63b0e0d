#pragma once
// The perception bridge: each sonar ping updates the world model, the circle estimates and the
// roadmap, and their facts are asserted in or retracted from the knowledge base as one
// transaction (the reasoner, attached to the store, derives the rest incrementally).
#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ontoplan/geometry/circle_merger.hpp"
#include "ontoplan/geometry/roadmap.hpp"
#include "ontoplan/geometry/world_model.hpp"
#include "ontoplan/kb/store.hpp"
#include "ontoplan/sim/scenario.hpp"
#include "ontoplan/sim/true_scene.hpp"

namespace ontoplan::sim {

/// What one ping changed, for the mission log.
struct PingSummary {
  std::size_t returns = 0, circles = 0, waypoints = 0, edges = 0;
  std::size_t edgesInvalidated = 0, blockedViews = 0;
  kb::Revision revision = 0;
};

class Perception {
 public:
  Perception(const Scenario& scenario, kb::Store& store, unsigned seed);
  ~Perception();

  /// A waypoint where a vehicle starts, named `name`.
  void addStartWaypoint(const std::string& name, const Eigen::Vector3d& position);
  /// Grows the roadmap's sampled part and asserts it.
  void buildRoadmap();
  /// A waypoint named `name` where a vehicle really is (it stopped between waypoints), joined
  /// to the roadmap by the free edges to its nearest vertices, asserted with those edges. False
  /// when the place is not free in the world model (then nothing changes).
  bool addWaypointAt(const std::string& name, const Eigen::Vector3d& position);
  /// One ping: map, circles, roadmap, views; the knowledge base follows.
  PingSummary ingest(const std::vector<SonarSlice>& slices);

  /// Where the waypoint of this PDDL name (its rdfs:label) is, if it is one.
  std::optional<Eigen::Vector3d> waypointPosition(const std::string& name) const;
  /// The knowledge-base node of the waypoint of this PDDL name.
  std::optional<kb::TermId> waypointNode(const std::string& name) const;
  /// Whether the knowledge base holds a roadmap edge between the waypoints of these names.
  bool hasEdge(const std::string& a, const std::string& b) const;
  /// Whether any edge of the roadmap the knowledge base holds leaves or reaches `waypoint`.
  bool hasAnyEdge(kb::TermId waypoint) const;
  const geometry::WorldModel& world() const { return world_; }
  const geometry::Roadmap& roadmap() const { return *roadmap_; }
  const geometry::CircleMerger& circles() const { return merger_; }
  /// Counts the changes to the roadmap the knowledge base holds (an edge or waypoint asserted
  /// or retracted): equal counts, same roadmap.
  std::size_t roadmapChanges() const { return roadmapChanges_; }
  /// The roadmap vertices that carry a waypoint of the knowledge base, by name.
  const std::map<std::string, std::size_t>& namedWaypoints() const { return byName_; }

 private:
  /// Adds a roadmap vertex at `position` (if free) and, in `tx`, its waypoint named `name` at
  /// `asserted`; the bridge's name maps follow. Its node, or nothing when the place is not free.
  std::optional<kb::TermId> addNamedVertex(kb::Transaction& tx, const std::string& name,
                                           const Eigen::Vector3d& position,
                                           const Eigen::Vector3d& asserted);
  /// In `tx`: `node` is a waypoint labelled `name`, at `position`.
  void assertWaypoint(kb::Transaction& tx, kb::TermId node, const std::string& name,
                      const Eigen::Vector3d& position);
  /// Roadmap vertex `vertex` is now the waypoint `name` (node `node`): the bridge's name maps,
  /// without the vertex that name had before.
  void nameVertex(const std::string& name, std::size_t vertex, kb::TermId node);
  void syncCircles(kb::Transaction& tx);
  void syncWaypoints(kb::Transaction& tx);
  /// Whether the world model shows structure just outside this circle's outline (it is part of
  /// something larger, not a cylinder standing on its own).
  bool attachedToStructure(const geometry::CircleFit& e) const;
  /// A waypoint's name, also before the transaction that labels it has committed.
  std::string nameOf(kb::TermId waypoint) const;
  void syncEdges(kb::Transaction& tx);
  std::size_t syncViews();
  void replaceNumber(kb::Transaction& tx, kb::TermId s, kb::TermId p, double v);
  /// Sets (auv:x, auv:y, auv:z) of a node, replacing earlier values.
  void assertPosition(kb::Transaction& tx, kb::TermId node, const Eigen::Vector3d& p);

  const Scenario& scenario_;
  kb::Store& store_;
  geometry::WorldModel world_;
  geometry::CircleMerger merger_;
  std::unique_ptr<geometry::Roadmap> roadmap_;
  std::map<std::size_t, std::set<long>> sliceDepths_;  // per track, the depths seen (cm)
  std::map<std::string, std::size_t> byName_;          // waypoint label -> roadmap vertex
  std::map<std::size_t, kb::TermId> nodeOf_;           // roadmap vertex -> waypoint node
  std::set<std::pair<kb::TermId, kb::TermId>> edges_;  // asserted edges (from, to)
  std::set<std::pair<kb::TermId, kb::TermId>> blocked_;
  std::map<kb::TermId, std::string> names_;  // waypoints this bridge named
  std::size_t roadmapChanges_ = 0;
};

}  // namespace ontoplan::sim
