#include "mcid/control/controller_tasks.hpp"

#include "mcid/control/admittance_task.hpp"
#include "mcid/control/angular_momentum_task.hpp"
#include "mcid/control/contact_set.hpp"
#include "mcid/control/frame_task.hpp"
#include "mcid/control/posture_task.hpp"
#include "mcid/control/wrench_tasks.hpp"
#include "mcid/control/zmp_com_task.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

std::vector<std::unique_ptr<Task>> makeControllerTasks(const Model& model,
                                                       const ContactSet& contacts,
                                                       const std::vector<bool>& contact_is_hand,
                                                       const std::vector<EffectorSlot>& effectors,
                                                       const ControllerParams& p) {
  std::vector<std::unique_ptr<Task>> tasks;
  auto link = [&](int c) -> const ContactLinkParams& {
    return contact_is_hand[static_cast<std::size_t>(c)] ? p.hands : p.feet;
  };
  tasks.push_back(std::make_unique<PostureTask>(model, p.posture));
  tasks.push_back(std::make_unique<FrameTask>("base", model, kBaseSlot, p.base));
  tasks.push_back(std::make_unique<FrameTask>("chest", model, kChestSlot, p.chest));
  tasks.push_back(std::make_unique<ZmpComTask>(model, p.com));
  tasks.push_back(std::make_unique<AngularMomentumTask>(model, p.angular_momentum));
  for (const EffectorSlot& e : effectors) {
    const ContactLinkParams& l = e.hand ? p.hands : p.feet;
    FrameTaskParams pose = l.pose;
    pose.weight = l.poseTaskWeight();  // scaled back to pose.weight off support (FrameTarget)
    // The feet log their asked and planned accelerations (the swing diagnosis, issue 12.7); the
    // hands do not, to keep the walk's full-rate log within issue 14.3's size.
    tasks.push_back(std::make_unique<FrameTask>(e.name + "_pose", model, e.slot, pose, !e.hand));
  }
  for (int c = 0; c < contacts.size(); ++c)
    tasks.push_back(std::make_unique<AdmittanceTask>(contacts, c, model.nv(), link(c).admittance));
  tasks.push_back(std::make_unique<ZmpTask>(contacts, p.zmp));
  tasks.push_back(std::make_unique<ForceDistributionTask>(contacts, p.force_distribution));
  for (int c = 0; c < contacts.size(); ++c)
    tasks.push_back(std::make_unique<LocalCopTask>(contacts, c, link(c).local_cop));
  return tasks;
}

}  // namespace mcid
