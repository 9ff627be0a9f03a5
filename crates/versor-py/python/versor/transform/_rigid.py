"""``RigidTransform`` placeholder."""


class RigidTransform:
    pass
