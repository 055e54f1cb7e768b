# The action vocabulary of the skill library (the paper's code uses the aliases).
# actor:   gripper = the robot's end effector; held = a movable part the gripper is holding.
# target:  part = any scene part; jointed = a part moved by a joint (its own, or that of the body
#          it is attached to); movable = a free body; support = any part that can carry a movable.
# require / obtain: the default state triples of the action; $actor and $target are replaced by
#          the subtask's actor and target. Task files may add more.
# primitives: the motion-level action primitives the subtask contains, in order;
#          joint_primitives: the same, by the type of the target's joint.
actions:
  approach:
    aliases: [move, move_to, reach]
    description: Bring the gripper to a pre-grasp pose at the target part.
    actor: gripper
    target: part
    require: []
    obtain: [[$actor, around, $target]]
    primitives: [move_to_pregrasp, move_to_grasp]
  grasp:
    aliases: [grip, hold]
    description: Close the gripper on a handle or other part of an articulated object.
    actor: gripper
    target: jointed
    require: [[$actor, around, $target], [$actor, holding, none]]
    obtain: [[$actor, state, closed], [$actor, holding, $target]]
    primitives: [close_gripper]
  pull:
    aliases: [open, push, swing, slide]
    description: Move the held part along its joint to the open end (a slide along its axis, a hinge along the arc about its axis).
    actor: gripper
    target: jointed
    require: [[$actor, holding, $target]]
    obtain: [[$target, joint_position, open]]
    primitives: [follow_joint_path]
    joint_primitives: {slide: [pull_along_axis], hinge: [swing_about_axis]}
  release:
    aliases: [drop, let_go, ungrasp]
    description: Open the gripper and move back from the part it holds.
    actor: gripper
    target: part
    require: [[$actor, holding, $target]]
    obtain: [[$actor, state, open], [$actor, holding, none]]
    primitives: [open_gripper, retreat]
  pick:
    aliases: [pick_up, take, grasp_object]
    description: Grasp a free object and lift it.
    actor: gripper
    target: movable
    require: [[$actor, around, $target], [$actor, holding, none]]
    obtain: [[$actor, state, closed], [$actor, holding, $target]]
    primitives: [close_gripper, lift]
  place:
    aliases: [put, put_down, move_to_place]
    description: Carry the held object to a designated spot on the target surface and set it down.
    actor: held
    target: support
    require: [[gripper, holding, $actor]]
    obtain: [[$actor, on, $target], [gripper, state, open], [gripper, holding, none]]
    primitives: [move_above_target, lower, open_gripper, retreat]
  stack:
    aliases: [stack_on, place_on]
    description: Set the held object down on top of another free object.
    actor: held
    target: movable
    require: [[gripper, holding, $actor]]
    obtain: [[$actor, on, $target], [gripper, state, open], [gripper, holding, none]]
    primitives: [move_above_target, lower, open_gripper, retreat]
