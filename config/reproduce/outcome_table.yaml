# The paper's outcome table: every simulation case of sections 5.1-5.3, as `mcid reproduce` runs
# it (docs/campaigns.md). `paper` is what the paper reports; mcid's outcome is measured. Paths are
# relative to this file; a scenario that does not exist yet is reported as such, never skipped.
# The ablations use the scenario's own criteria (they are the same walks).
# On every row: the QP's wall-clock budget off, so that a row's outcome depends on its seed, not on
# the machine's load (docs/bullet_sim.md, "Determinism and the QP's time budget").
sets: [controller.params.qp.time_limit_fraction=0]
rows:
  # --- 5.1: the 11-step biped walk in three worlds ------------------------------------------
  - id: flat
    section: "5.1 a"
    description: 11-step walk, flat floor
    scenario: ../scenarios/flat_walk.yaml
    paper: {success: true, outcome: "walks the 11 steps (Fig. 7)"}
    quick: true
    figures: {7: zmp_com.png}
  - id: scaffold
    section: "5.1 b"
    description: 11-step walk inside the narrow scaffold
    scenario: ../scenarios/scaffold_walk.yaml
    paper: {success: true, outcome: "walks through; the arms hit the guardrail, yaw deviation (Figs. 4, 8)"}
    figures: {8: zmp_com.png}
  - id: uneven_entrance
    section: "5.1 c"
    description: 11-step walk on the uneven floor through the scaffold entrance
    scenario: ../scenarios/entrance_walk.yaml
    paper: {success: true, outcome: "walks through; the shoulder hits the entrance, edge contact (Figs. 5, 6, 9)"}
    figures: {9: zmp_com.png, 14: integral_term.png, 15: integral_term.png, 16: foot_tracking.png}
  # --- 5.2: multi-contact locomotion ----------------------------------------------------------
  - id: multi_contact
    section: "5.2"
    description: "sideways walk, palms on the guardrail's plates, level on TALOS (its wrists: docs/control.md, section 5.2), LF → LH → RH → RF × 3"
    scenario: ../scenarios/multi_contact_walk_level.yaml
    paper: {success: true, outcome: "walks the three cycles (Figs. 11-13)"}
    figures: {13: zmp_com.png, 17: contact_forces.png, 19: ratios.png}
  - id: multi_contact_jvrc1
    section: "5.2"
    description: "the same walk on the paper's 45° plates, on JVRC-1 (100 N·m wrists; what is adapted to it: the scenario's header, docs/control.md \"JVRC-1's 45° walk, shipped\")"
    scenario: ../scenarios/jvrc1/multi_contact_walk.yaml
    paper: {success: true, outcome: "walks the three cycles (Figs. 11-13)"}
  # --- 5.3.1: anti-windup off, K = 0.2 and 2.0 diag(M) ----------------------------------------
  - id: flat_no_antiwindup_l0_2
    section: "5.3.1 b"
    description: flat floor, no anti-windup, λ = 0.2
    scenario: ../scenarios/flat_walk.yaml
    sets: [controller.params.anti_windup.enabled=false, controller.params.torque_law.lambda=0.2]
    paper: {success: true, outcome: "the only case without anti-windup that succeeded"}
    quick: true
  - id: flat_no_antiwindup_l2
    section: "5.3.1 c"
    description: flat floor, no anti-windup, λ = 2
    scenario: ../scenarios/flat_walk.yaml
    sets: [controller.params.anti_windup.enabled=false, controller.params.torque_law.lambda=2.0]
    paper: {success: false, outcome: "became unstable (estimation and friction errors wind up)"}
    quick: true
  - id: scaffold_no_antiwindup_l0_2
    section: "5.3.1 b"
    description: scaffold, no anti-windup, λ = 0.2
    scenario: ../scenarios/scaffold_walk.yaml
    sets: [controller.params.anti_windup.enabled=false, controller.params.torque_law.lambda=0.2]
    paper: {success: false, outcome: "became unstable"}
  - id: scaffold_no_antiwindup_l2
    section: "5.3.1 c"
    description: scaffold, no anti-windup, λ = 2
    scenario: ../scenarios/scaffold_walk.yaml
    sets: [controller.params.anti_windup.enabled=false, controller.params.torque_law.lambda=2.0]
    paper: {success: false, outcome: "became unstable"}
  - id: uneven_no_antiwindup_l0_2
    section: "5.3.1 b"
    description: uneven floor and entrance, no anti-windup, λ = 0.2
    scenario: ../scenarios/entrance_walk.yaml
    sets: [controller.params.anti_windup.enabled=false, controller.params.torque_law.lambda=0.2]
    paper: {success: false, outcome: "poor foot tracking in y, failed (Fig. 16)"}
    figures: {16: foot_tracking.png}
  - id: uneven_no_antiwindup_l2
    section: "5.3.1 c"
    description: uneven floor and entrance, no anti-windup, λ = 2
    scenario: ../scenarios/entrance_walk.yaml
    sets: [controller.params.anti_windup.enabled=false, controller.params.torque_law.lambda=2.0]
    paper: {success: false, outcome: "the integral terms wind up to the torque limits, unstable (Figs. 14, 15)"}
    figures: {14: integral_term.png, 15: integral_term.png}
  - id: multi_contact_no_antiwindup_l0_2
    section: "5.3.1 b"
    description: multi-contact walk, no anti-windup, λ = 0.2
    scenario: ../scenarios/multi_contact_walk_level.yaml
    sets: [controller.params.anti_windup.enabled=false, controller.params.torque_law.lambda=0.2]
    paper: {success: false, outcome: "became unstable"}
  - id: multi_contact_no_antiwindup_l2
    section: "5.3.1 c"
    description: multi-contact walk, no anti-windup, λ = 2
    scenario: ../scenarios/multi_contact_walk_level.yaml
    sets: [controller.params.anti_windup.enabled=false, controller.params.torque_law.lambda=2.0]
    paper: {success: false, outcome: "became unstable"}
  # --- 5.3.2: null-space admittance (eq. 45) against the original one (eq. 42) ---------------
  - id: flat_original_admittance
    section: "5.3.2 b"
    description: flat floor, original admittance (eq. 42)
    scenario: ../scenarios/flat_walk.yaml
    sets: [controller.params.tasks.feet.admittance.null_space=false]
    paper: {success: true, outcome: "no noticeable difference in biped walking"}
    quick: true
  - id: scaffold_original_admittance
    section: "5.3.2 b"
    description: scaffold, original admittance (eq. 42)
    scenario: ../scenarios/scaffold_walk.yaml
    sets: [controller.params.tasks.feet.admittance.null_space=false]
    paper: {success: true, outcome: "no noticeable difference in biped walking"}
  - id: uneven_original_admittance
    section: "5.3.2 b"
    description: uneven floor and entrance, original admittance (eq. 42)
    scenario: ../scenarios/entrance_walk.yaml
    sets: [controller.params.tasks.feet.admittance.null_space=false]
    paper: {success: true, outcome: "no noticeable difference in biped walking"}
  - id: multi_contact_original_admittance
    section: "5.3.2 b"
    description: multi-contact walk, original admittance (eq. 42)
    scenario: ../scenarios/multi_contact_walk_level.yaml
    sets: [controller.params.tasks.feet.admittance.null_space=false,
           controller.params.tasks.hands.admittance.null_space=false]
    paper: {success: false, outcome: "internal forces disrupt the force distribution: ratios and forces tracked worse (Figs. 18, 20)"}
    figures: {18: contact_forces.png, 20: ratios.png}
  - id: multi_contact_jvrc1_original_admittance
    section: "5.3.2 b"
    description: "multi-contact walk on the 45° plates (JVRC-1), original admittance (eq. 42)"
    scenario: ../scenarios/jvrc1/multi_contact_walk.yaml
    sets: [controller.params.tasks.feet.admittance.null_space=false,
           controller.params.tasks.hands.admittance.null_space=false]
    paper: {success: false, outcome: "internal forces disrupt the force distribution: ratios and forces tracked worse (Figs. 18, 20)"}
# Figure 10: the CoM feasible regions along the multi-contact plan (`mcid cfr --plan`).
cfr_figures:
  - {figure: 10, plan: ../plans/multi_contact.yaml, quick: false}
