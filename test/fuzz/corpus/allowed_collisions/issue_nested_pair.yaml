pairs:
  - [[base_link], torso_lift_link, adjacent]
