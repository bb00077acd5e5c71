<mujoco model="panto_6x1">
  <compiler angle="radian" />
  <option timestep="1" tolerance="1e-10" gravity="0 0 0" integrator="discrete" iterations="200">
    <flag contact="disable" gravity="disable" energy="enable" />
  </option>
  <size memory="35634432" />
  <statistic extent="78" center="39 0 0" />
  <visual>
    <global offwidth="1280" offheight="720" />
  </visual>
  <default>
    <geom contype="0" conaffinity="0" density="1e-09" />
    <equality solref="1e-06" solimp="0.9999 0.9999" />
    <default class="link">
      <geom size="0.5 0 0" type="capsule" group="1" rgba="0.85 0.75 0.55 1" />
    </default>
    <default class="pivot">
      <geom size="0.45 1 0" type="cylinder" group="1" rgba="0.3 0.3 0.35 1" />
    </default>
    <default class="node">
      <geom size="0.3 0 0" group="2" rgba="0.6 0.5 0.35 1" />
    </default>
    <default class="visual">
      <geom group="2" rgba="0.5 0.55 0.6 0.6" density="0" />
      <site size="0.15 0 0" group="3" />
    </default>
  </default>
  <worldbody>
    <body name="grip_left" pos="-1.625 0.0 0.0" quat="1.0 0.0 0.0 0.0">
      <geom name="grip_left" class="visual" size="1.0 18.25 2.0" type="box" density="1e-06" />
      <site name="site_N1" class="visual" pos="1.625 13.0 0.0" />
      <site name="site_N2" class="visual" pos="1.625 -13.0 0.0" />
      <site name="site_P47" class="visual" pos="-1.625 -16.25 0.0" />
      <site name="site_P49" class="visual" pos="-1.625 16.25 0.0" />
      <body name="P11" pos="4.875 -9.75 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
        <joint name="b1_7" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_0" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P11" class="node" />
        <geom name="link0" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P12_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_0" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_1" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P12_c1" class="node" />
          <geom name="link1" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P29" pos="4.875 9.75 0.0" quat="0.9238795325112867 0.0 0.0 -0.3826834323650898">
        <joint name="b1_30" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_24" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P29" class="node" />
        <geom name="link24" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P30_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_23" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_25" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P30_c1" class="node" />
          <geom name="link25" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="grip_right" pos="79.625 0.0 0.0" quat="1.0 0.0 0.0 0.0">
      <joint name="grip_x" type="slide" armature="5.85e-06" damping="0.39 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <geom name="grip_right" class="visual" size="1.0 18.25 2.0" type="box" density="1e-06" />
      <site name="site_N10" class="visual" pos="-1.625 13.0 0.0" />
      <site name="site_N11" class="visual" pos="-1.625 -13.0 0.0" />
      <site name="site_P48" class="visual" pos="1.625 16.25 0.0" />
      <site name="site_P50" class="visual" pos="1.625 -16.25 0.0" />
      <body name="P46" pos="-4.875 -9.75 0.0" quat="0.38268343236508984 0.0 0.0 0.9238795325112867">
        <joint name="b1_45" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_47" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P46" class="node" />
        <geom name="link47" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P45" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_44r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_46" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P45" class="node" />
          <geom name="link46" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P28" pos="-4.875 9.75 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
        <joint name="b1_22" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_23" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P28" class="node" />
        <geom name="link23" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P27" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_21r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_22" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P27" class="node" />
          <geom name="link22" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N6" pos="39.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N6_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N6_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N6_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N6" class="node" />
      <geom name="pivot6" class="pivot" />
      <body name="P19" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_11" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P19" class="node" />
        <geom name="link11" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P18" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_10r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_10" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P18" class="node" />
          <geom name="link10" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P20" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_11" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_12" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P20" class="node" />
        <geom name="link12" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P21" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_12" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_13" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P21" class="node" />
          <geom name="link13" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P37" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_7r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_35" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P37" class="node" />
        <geom name="link35" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P36" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_33r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_34" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P36" class="node" />
          <geom name="link34" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P38" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_8" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_36" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P38" class="node" />
        <geom name="link36" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P39" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_35" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_37" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P39" class="node" />
          <geom name="link37" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N9" pos="65.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N9_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N9_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N9_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N9" class="node" />
      <geom name="pivot9" class="pivot" />
      <body name="P25" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_19" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P25" class="node" />
        <geom name="link19" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P24" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_17r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_18" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P24" class="node" />
          <geom name="link18" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P26" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_18" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_20" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P26" class="node" />
        <geom name="link20" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P27_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_19" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_21" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P27_c1" class="node" />
          <geom name="link21" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P43" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_13r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_43" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P43" class="node" />
        <geom name="link43" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P42" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_40r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_42" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P42" class="node" />
          <geom name="link42" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P44" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_14" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_44" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P44" class="node" />
        <geom name="link44" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P45_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_42" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_45" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P45_c1" class="node" />
          <geom name="link45" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N8" pos="52.0 -13.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N8_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N8_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N8_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N8" class="node" />
      <geom name="pivot8" class="pivot" />
      <body name="P23" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_16" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P23" class="node" />
        <geom name="link16" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P24_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_15" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_17" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P24_c1" class="node" />
          <geom name="link17" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P40" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_11" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_39" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P40" class="node" />
        <geom name="link39" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P39_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_37r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_38" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P39_c1" class="node" />
          <geom name="link38" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N7" pos="52.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N7_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N7_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N7_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N7" class="node" />
      <geom name="pivot7" class="pivot" />
      <body name="P22" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_15" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P22" class="node" />
        <geom name="link15" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P21_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_14r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_14" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P21_c1" class="node" />
          <geom name="link14" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P41" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_10" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_40" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P41" class="node" />
        <geom name="link40" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P42_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_38" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_41" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P42_c1" class="node" />
          <geom name="link41" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N5" pos="26.0 -13.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N5_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N5_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N5_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N5" class="node" />
      <geom name="pivot5" class="pivot" />
      <body name="P17" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_8" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P17" class="node" />
        <geom name="link8" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P18_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_8" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_9" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P18_c1" class="node" />
          <geom name="link9" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P34" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_5" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_31" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P34" class="node" />
        <geom name="link31" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P33" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_29r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_30" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P33" class="node" />
          <geom name="link30" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N4" pos="26.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N4_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N4_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N4_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N4" class="node" />
      <geom name="pivot4" class="pivot" />
      <body name="P16" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_7" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P16" class="node" />
        <geom name="link7" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P15" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_6r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_6" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P15" class="node" />
          <geom name="link6" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P35" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_4" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_32" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P35" class="node" />
        <geom name="link32" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P36_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_31" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_33" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P36_c1" class="node" />
          <geom name="link33" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N3" pos="13.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N3_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N3_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N3_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N3" class="node" />
      <geom name="pivot3" class="pivot" />
      <body name="P13" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_3" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P13" class="node" />
        <geom name="link3" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P12" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_2r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_2" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P12" class="node" />
          <geom name="link2" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P14" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_3" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_4" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P14" class="node" />
        <geom name="link4" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P15_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_4" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_5" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P15_c1" class="node" />
          <geom name="link5" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P31" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_1r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_27" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P31" class="node" />
        <geom name="link27" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P30" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_25r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_26" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P30" class="node" />
          <geom name="link26" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P32" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_2" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_28" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P32" class="node" />
        <geom name="link28" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P33_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_27" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_29" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P33_c1" class="node" />
          <geom name="link29" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="b1_1" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N3_r" coef="1" />
      <joint joint="b1_2r" coef="1" />
      <joint joint="b1_7" coef="-1" />
      <joint joint="b1_0" coef="-1" />
    </fixed>
    <fixed name="b1_5" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N4_r" coef="1" />
      <joint joint="b1_6r" coef="1" />
      <joint joint="N3_r" coef="-1" />
      <joint joint="b1_3" coef="-1" />
      <joint joint="b1_4" coef="-1" />
    </fixed>
    <fixed name="b1_9" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N6_r" coef="1" />
      <joint joint="b1_10r" coef="1" />
      <joint joint="N5_r" coef="-1" />
      <joint joint="b1_8" coef="-1" />
    </fixed>
    <fixed name="b1_13" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N7_r" coef="1" />
      <joint joint="b1_14r" coef="1" />
      <joint joint="N6_r" coef="-1" />
      <joint joint="b1_11" coef="-1" />
      <joint joint="b1_12" coef="-1" />
    </fixed>
    <fixed name="b1_16" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N9_r" coef="1" />
      <joint joint="b1_17r" coef="1" />
      <joint joint="N8_r" coef="-1" />
      <joint joint="b1_15" coef="-1" />
    </fixed>
    <fixed name="b1_20" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="b1_22" coef="1" />
      <joint joint="b1_21r" coef="1" />
      <joint joint="N9_r" coef="-1" />
      <joint joint="b1_18" coef="-1" />
      <joint joint="b1_19" coef="-1" />
    </fixed>
    <fixed name="b1_24" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N3_r" coef="1" />
      <joint joint="s2_1r" coef="1" />
      <joint joint="b1_25r" coef="1" />
      <joint joint="b1_30" coef="-1" />
      <joint joint="b1_23" coef="-1" />
    </fixed>
    <fixed name="b1_26" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_2" coef="1" />
      <joint joint="s2_1r" coef="-1" />
    </fixed>
    <fixed name="b1_28" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N5_r" coef="1" />
      <joint joint="s2_5" coef="1" />
      <joint joint="b1_29r" coef="1" />
      <joint joint="N3_r" coef="-1" />
      <joint joint="s2_2" coef="-1" />
      <joint joint="b1_27" coef="-1" />
    </fixed>
    <fixed name="b1_32" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N6_r" coef="1" />
      <joint joint="s2_7r" coef="1" />
      <joint joint="b1_33r" coef="1" />
      <joint joint="N4_r" coef="-1" />
      <joint joint="s2_4" coef="-1" />
      <joint joint="b1_31" coef="-1" />
    </fixed>
    <fixed name="b1_34" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_8" coef="1" />
      <joint joint="s2_7r" coef="-1" />
    </fixed>
    <fixed name="b1_36" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N8_r" coef="1" />
      <joint joint="s2_11" coef="1" />
      <joint joint="b1_37r" coef="1" />
      <joint joint="N6_r" coef="-1" />
      <joint joint="s2_8" coef="-1" />
      <joint joint="b1_35" coef="-1" />
    </fixed>
    <fixed name="b1_39" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N9_r" coef="1" />
      <joint joint="s2_13r" coef="1" />
      <joint joint="b1_40r" coef="1" />
      <joint joint="N7_r" coef="-1" />
      <joint joint="s2_10" coef="-1" />
      <joint joint="b1_38" coef="-1" />
    </fixed>
    <fixed name="b1_41" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_14" coef="1" />
      <joint joint="s2_13r" coef="-1" />
    </fixed>
    <fixed name="b1_43" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="b1_45" coef="1" />
      <joint joint="b1_44r" coef="1" />
      <joint joint="N9_r" coef="-1" />
      <joint joint="s2_14" coef="-1" />
      <joint joint="b1_42" coef="-1" />
    </fixed>
    <fixed name="s2_0" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_1r" coef="1" />
      <joint joint="b1_3" coef="-1" />
    </fixed>
    <fixed name="s2_3" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_3" coef="1" />
      <joint joint="s2_2" coef="-1" />
    </fixed>
    <fixed name="s2_6" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_7r" coef="1" />
      <joint joint="b1_11" coef="-1" />
    </fixed>
    <fixed name="s2_9" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_11" coef="1" />
      <joint joint="s2_8" coef="-1" />
    </fixed>
    <fixed name="s2_12" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_13r" coef="1" />
      <joint joint="b1_18" coef="-1" />
    </fixed>
    <fixed name="s2_15" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_18" coef="1" />
      <joint joint="s2_14" coef="-1" />
    </fixed>
  </tendon>
  <equality>
    <connect name="pin_P12_c1" body1="P12_c1" body2="P12" anchor="0 0 0" />
    <connect name="pin_P15_c1" body1="P15_c1" body2="P15" anchor="0 0 0" />
    <connect name="pin_P18_c1" body1="P18_c1" body2="P18" anchor="0 0 0" />
    <connect name="pin_P21_c1" body1="P21_c1" body2="P21" anchor="0 0 0" />
    <connect name="pin_P24_c1" body1="P24_c1" body2="P24" anchor="0 0 0" />
    <connect name="pin_P27_c1" body1="P27_c1" body2="P27" anchor="0 0 0" />
    <connect name="pin_P30_c1" body1="P30_c1" body2="P30" anchor="0 0 0" />
    <connect name="pin_P33_c1" body1="P33_c1" body2="P33" anchor="0 0 0" />
    <connect name="pin_P36_c1" body1="P36_c1" body2="P36" anchor="0 0 0" />
    <connect name="pin_P39_c1" body1="P39_c1" body2="P39" anchor="0 0 0" />
    <connect name="pin_P42_c1" body1="P42_c1" body2="P42" anchor="0 0 0" />
    <connect name="pin_P45_c1" body1="P45_c1" body2="P45" anchor="0 0 0" />
  </equality>
  <actuator>
    <general name="grip_drive" joint="grip_x" ctrlrange="-121 121" input="pos" biastype="affine" gainprm="6500" biasprm="0 -6500" />
  </actuator>
  <custom>
    <text name="panto_mj" data="{&quot;format&quot;:&quot;panto-mjcf/1&quot;,&quot;specimen&quot;:{&quot;nx&quot;:6,&quot;ny&quot;:1,&quot;pitch_mm&quot;:13.0,&quot;subdivisions&quot;:4},&quot;u_max_mm&quot;:12.0,&quot;layout&quot;:&quot;star&quot;,&quot;cosine&quot;:&quot;taylor4&quot;,&quot;stiffness&quot;:{&quot;a_N_per_mm&quot;:6.5,&quot;b_Nmm&quot;:2.0,&quot;s_Nmm&quot;:2.2},&quot;bending&quot;:&quot;cosine&quot;,&quot;families&quot;:[{&quot;index&quot;:0,&quot;cls&quot;:&quot;Axial&quot;,&quot;kind&quot;:&quot;a&quot;,&quot;n&quot;:48,&quot;law&quot;:&quot;Quadratic&quot;,&quot;law_params&quot;:{},&quot;structure&quot;:&quot;lattice:0&quot;},{&quot;index&quot;:1,&quot;cls&quot;:&quot;Angle&quot;,&quot;kind&quot;:&quot;b&quot;,&quot;n&quot;:46,&quot;law&quot;:&quot;Cosine&quot;,&quot;law_params&quot;:{},&quot;structure&quot;:&quot;lattice:1&quot;},{&quot;index&quot;:2,&quot;cls&quot;:&quot;Angle&quot;,&quot;kind&quot;:&quot;s&quot;,&quot;n&quot;:16,&quot;law&quot;:&quot;Quadratic&quot;,&quot;law_params&quot;:{},&quot;structure&quot;:&quot;lattice:2&quot;}],&quot;dynamics&quot;:{&quot;tau_s&quot;:3e-05,&quot;zeta&quot;:1.0},&quot;visual&quot;:{&quot;beam_mm&quot;:1.0,&quot;layer_gap_mm&quot;:2.0,&quot;pivot_diameter_mm&quot;:0.9,&quot;pivot_height_mm&quot;:2.0,&quot;density_t_per_mm3&quot;:1e-09},&quot;units&quot;:&quot;length mm, force N, time s, mass t, energy N*mm, angle rad&quot;}" />
  </custom>
</mujoco>
