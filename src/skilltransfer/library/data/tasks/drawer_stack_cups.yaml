# The reference task of the skill library (paper Fig. 1): the robot knows how to open the drawer,
# take the cups out and stack them.
name: drawer_stack_cups
description: Open the drawer, take the cups out and stack them on the table.
scene: drawer_cabinet
target: cabinet
subtasks:
  - {action: approach, actor: gripper, target: drawer_handle,
     require: [[gripper, state, open], [gripper, holding, none]],
     obtain: [[gripper, around, drawer_handle]]}
  - {action: grasp, actor: gripper, target: drawer_handle,
     require: [[gripper, around, drawer_handle], [gripper, holding, none]],
     obtain: [[gripper, state, closed], [gripper, holding, drawer_handle]]}
  - {action: pull, actor: gripper, target: drawer_handle,
     require: [[gripper, holding, drawer_handle], [drawer, joint_position, closed]],
     obtain: [[drawer, joint_position, open]]}
  - {action: release, actor: gripper, target: drawer_handle,
     require: [[gripper, holding, drawer_handle]],
     obtain: [[gripper, state, open], [gripper, holding, none]]}
  - {action: approach, actor: gripper, target: cup_1,
     require: [[drawer, joint_position, open], [gripper, holding, none], [cup_1, in, drawer]],
     obtain: [[gripper, around, cup_1]]}
  - {action: pick, actor: gripper, target: cup_1,
     require: [[gripper, around, cup_1], [gripper, holding, none]],
     obtain: [[gripper, state, closed], [gripper, holding, cup_1]]}
  - {action: place, actor: cup_1, target: table,
     require: [[gripper, holding, cup_1]],
     obtain: [[cup_1, on, table], [gripper, state, open], [gripper, holding, none]],
     parameters: {at: [-0.15, -0.25]}}
  - {action: approach, actor: gripper, target: cup_2,
     require: [[drawer, joint_position, open], [gripper, holding, none], [cup_2, in, drawer]],
     obtain: [[gripper, around, cup_2]]}
  - {action: pick, actor: gripper, target: cup_2,
     require: [[gripper, around, cup_2], [gripper, holding, none]],
     obtain: [[gripper, state, closed], [gripper, holding, cup_2]]}
  - {action: stack, actor: cup_2, target: cup_1,
     require: [[gripper, holding, cup_2], [cup_1, on, table]],
     obtain: [[cup_2, on, cup_1], [gripper, state, open], [gripper, holding, none]]}
