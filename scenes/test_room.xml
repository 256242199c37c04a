<!-- A small room for render checks and benchmarks: floor, walls, a pillar, a display case and capsule
     people all around a camera near the middle, lit by world-fixed lights (no headlight shading). -->
<mujoco model="render_test_room">
  <visual>
    <map znear="0.01" zfar="50"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.55 0.55 0.5" rgb2="0.35 0.35 0.32" width="256" height="256"/>
    <material name="floor" texture="grid" texrepeat="8 8"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1" castshadow="false"/>
    <light directional="true" pos="0 0 6" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false"/>
    <geom name="floor" type="plane" size="8 8 0.1" material="floor"/>
    <geom name="wall_north" type="box" pos="6 0 1.5" size="0.1 6 1.5" rgba="0.8 0.75 0.6 1"/>
    <geom name="wall_south" type="box" pos="-6 0 1.5" size="0.1 6 1.5" rgba="0.6 0.7 0.8 1"/>
    <geom name="wall_east" type="box" pos="0 -6 1.5" size="6 0.1 1.5" rgba="0.7 0.8 0.6 1"/>
    <geom name="wall_west" type="box" pos="0 6 1.5" size="6 0.1 1.5" rgba="0.8 0.6 0.7 1"/>
    <geom name="ceiling" type="box" pos="0 0 3.05" size="6 6 0.05" rgba="0.9 0.9 0.9 1"/>
    <geom name="pillar" type="cylinder" pos="2.5 1.2 1.5" size="0.3 1.5" rgba="0.5 0.5 0.55 1"/>
    <geom name="case" type="box" pos="3 -2 0.5" size="0.6 0.4 0.5" rgba="0.3 0.25 0.2 1"/>
    <geom name="ball" type="sphere" pos="1.5 -0.6 1.1" size="0.25" rgba="0.9 0.2 0.2 1"/>
    <body name="person_1" pos="3.5 0.3 0">
      <geom name="p1_body" type="capsule" fromto="0 0 0.25 0 0 1.35" size="0.22" rgba="0.2 0.3 0.8 1"/>
      <geom name="p1_head" type="sphere" pos="0 0 1.6" size="0.12" rgba="0.9 0.75 0.6 1"/>
    </body>
    <body name="person_2" pos="2.0 2.5 0">
      <geom name="p2_body" type="capsule" fromto="0 0 0.25 0 0 1.3" size="0.2" rgba="0.2 0.3 0.8 1"/>
      <geom name="p2_head" type="sphere" pos="0 0 1.55" size="0.12" rgba="0.3 0.2 0.1 1"/>
    </body>
    <body name="person_3" pos="0.3 -2.2 0">
      <geom name="p3_body" type="capsule" fromto="0 0 0.25 0 0 1.4" size="0.21" rgba="0.7 0.2 0.6 1"/>
      <geom name="p3_head" type="sphere" pos="0 0 1.65" size="0.12" rgba="0.8 0.6 0.5 1"/>
    </body>
    <geom name="box_left" type="box" pos="0.8 3 0.4" size="0.4 0.4 0.4" rgba="0.2 0.7 0.3 1"/>
    <geom name="box_right" type="box" pos="1 -4 0.8" size="0.3 0.3 0.8" rgba="0.9 0.6 0.1 1"/>
    <geom name="box_up" type="box" pos="0.5 0.2 2.6" size="0.5 0.5 0.1" rgba="0.1 0.6 0.7 1"/>
  </worldbody>
</mujoco>
