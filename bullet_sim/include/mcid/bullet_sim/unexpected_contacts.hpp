#pragma once
// The robot's unexpected contacts over a run: contacts with the world that no expected surface
// (a surface of the plan) explains — an arm against a guardrail, a shoulder against a door frame
// (paper section 5.1, Figures 4-6). Fed with the plant's state after every step; gives the run
// summary's figures per link and, every tick, what the log marks.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/world_geometry.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

/// One link's unexpected contacts over a run.
struct UnexpectedContactRecord {
  std::string link;                    ///< the model body (URDF link) touched
  std::vector<std::string> obstacles;  ///< the world boxes it touched, in order of first touch
  int episodes = 0;                    ///< separate contacts: apart by more than the episode gap
  double first_time = 0.0;             ///< s
  double last_time = 0.0;              ///< s
  double impulse = 0.0;    ///< N·s: the time integral of the summed |f| of its contact points
  double max_force = 0.0;  ///< N: the largest summed |f| of one step
};

class UnexpectedContactMonitor {
 public:
  /// `episode_gap`: s without contact that separate two episodes of the same link.
  UnexpectedContactMonitor(const Model& model,
                           const WorldGeometry& world,
                           double episode_gap = 0.05);

  /// After a plant step of `dt` s that ended at `state.time`. Allocation-free, except the first
  /// time a link touches an obstacle.
  void update(const PlantState& state, double dt);

  // The last step, for the log.
  int linksInContact() const { return links_in_contact_; }
  double force() const { return force_; }  ///< N: the summed |f| over every link
  /// The link with the largest |f| (model body index, -1: none) and its point of contact (world).
  double strongestLink() const { return strongest_link_; }
  const Eigen::Vector3d& strongestPoint() const { return strongest_point_; }

  // The run so far.
  int episodes() const;
  double firstTime() const { return first_time_; }  ///< s, -1: none yet
  double impulse() const;                           ///< N·s, every link
  double maxForce() const;                          ///< N, the largest of any link
  /// The links that had an unexpected contact, in order of their first.
  std::vector<UnexpectedContactRecord> records() const;

 private:
  struct LinkState {
    UnexpectedContactRecord record;
    bool touched = false;
    double last_contact = -1e300;
    std::vector<int> boxes;
  };
  const WorldGeometry& world_;
  double episode_gap_;
  std::vector<LinkState> links_;
  std::vector<int> order_;  ///< links by first contact
  int links_in_contact_ = 0;
  double force_ = 0.0, strongest_link_ = -1.0, first_time_ = -1.0;
  Eigen::Vector3d strongest_point_ = Eigen::Vector3d::Zero();
};

}  // namespace mcid
