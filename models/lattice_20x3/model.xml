<mujoco model="panto_20x3">
  <compiler angle="radian" />
  <option timestep="1" tolerance="1e-10" gravity="0 0 0" integrator="discrete" iterations="200">
    <flag contact="disable" gravity="disable" energy="enable" />
  </option>
  <size memory="52482432" />
  <statistic extent="260" center="130 0 0" />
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
    <body name="grip_left" pos="-1.95 0.0 0.0" quat="1.0 0.0 0.0 0.0">
      <geom name="grip_left" class="visual" size="1.0 44.25 2.0" type="box" density="1e-06" />
      <site name="site_N1" class="visual" pos="1.95 39.0 0.0" />
      <site name="site_N2" class="visual" pos="1.95 13.0 0.0" />
      <site name="site_N3" class="visual" pos="1.95 -13.0 0.0" />
      <site name="site_N4" class="visual" pos="1.95 -39.0 0.0" />
      <site name="site_P434" class="visual" pos="-1.3 9.75 0.0" />
      <site name="site_P435" class="visual" pos="-1.3 -16.25 0.0" />
      <site name="site_P436" class="visual" pos="-1.3 -42.25 0.0" />
      <site name="site_P440" class="visual" pos="-1.3 42.25 0.0" />
      <site name="site_P441" class="visual" pos="-1.3 16.25 0.0" />
      <site name="site_P442" class="visual" pos="-1.3 -9.75 0.0" />
      <body name="P74" pos="5.2 16.25 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
        <joint name="b1_7" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_0" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P74" class="node" />
        <geom name="link0" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P75_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_0" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_1" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P75_c1" class="node" />
          <geom name="link1" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P272" pos="5.2 9.75 0.0" quat="0.9238795325112867 0.0 0.0 -0.3826834323650898">
        <joint name="b1_273" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_264" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P272" class="node" />
        <geom name="link264" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P273_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_258" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_265" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P273_c1" class="node" />
          <geom name="link265" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P254" pos="5.2 35.75 0.0" quat="0.9238795325112867 0.0 0.0 -0.3826834323650898">
        <joint name="b1_257" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_240" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P254" class="node" />
        <geom name="link240" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P255_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_234" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_241" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P255_c1" class="node" />
          <geom name="link241" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P92" pos="5.2 -35.75 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
        <joint name="b1_47" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_24" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P92" class="node" />
        <geom name="link24" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P93_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_24" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_25" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P93_c1" class="node" />
          <geom name="link25" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P80" pos="5.2 -9.75 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
        <joint name="b1_23" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_8" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P80" class="node" />
        <geom name="link8" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P81_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_8" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_9" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P81_c1" class="node" />
          <geom name="link9" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P284" pos="5.2 -16.25 0.0" quat="0.9238795325112867 0.0 0.0 -0.3826834323650898">
        <joint name="b1_281" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_280" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P284" class="node" />
        <geom name="link280" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P285_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_274" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_281" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P285_c1" class="node" />
          <geom name="link281" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="grip_right" pos="261.95 0.0 0.0" quat="1.0 0.0 0.0 0.0">
      <joint name="grip_x" type="slide" armature="5.85e-06" damping="0.39 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <geom name="grip_right" class="visual" size="1.0 44.25 2.0" type="box" density="1e-06" />
      <site name="site_N71" class="visual" pos="-1.9499999999999886 39.0 0.0" />
      <site name="site_N72" class="visual" pos="-1.9499999999999886 13.0 0.0" />
      <site name="site_N73" class="visual" pos="-1.9499999999999886 -13.0 0.0" />
      <site name="site_N74" class="visual" pos="-1.9499999999999886 -39.0 0.0" />
      <site name="site_P437" class="visual" pos="1.3000000000000114 42.25 0.0" />
      <site name="site_P438" class="visual" pos="1.3000000000000114 16.25 0.0" />
      <site name="site_P439" class="visual" pos="1.3000000000000114 -9.75 0.0" />
      <site name="site_P443" class="visual" pos="1.3000000000000114 -42.25 0.0" />
      <site name="site_P444" class="visual" pos="1.3000000000000114 -16.25 0.0" />
      <site name="site_P445" class="visual" pos="1.3000000000000114 9.75 0.0" />
      <body name="P247" pos="-5.199999999999989 9.75 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
        <joint name="b1_225" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_231" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P247" class="node" />
        <geom name="link231" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P246_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_224r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_230" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P246_c1" class="node" />
          <geom name="link230" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P433" pos="-5.199999999999989 16.25 0.0" quat="0.38268343236508984 0.0 0.0 0.9238795325112867">
        <joint name="b1_467" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_479" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P433" class="node" />
        <geom name="link479" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P432" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_466r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_478" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P432" class="node" />
          <geom name="link478" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P235" pos="-5.199999999999989 35.75 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
        <joint name="b1_209" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_215" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P235" class="node" />
        <geom name="link215" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P234" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_208r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_214" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P234" class="node" />
          <geom name="link214" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P415" pos="-5.199999999999989 -35.75 0.0" quat="0.38268343236508984 0.0 0.0 0.9238795325112867">
        <joint name="b1_443" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_455" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P415" class="node" />
        <geom name="link455" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P414" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_442r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_454" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P414" class="node" />
          <geom name="link454" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P253" pos="-5.199999999999989 -16.25 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
        <joint name="b1_233" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_239" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P253" class="node" />
        <geom name="link239" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P252" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_232r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_238" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P252" class="node" />
          <geom name="link238" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P427" pos="-5.199999999999989 -9.75 0.0" quat="0.38268343236508984 0.0 0.0 0.9238795325112867">
        <joint name="b1_459" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_471" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P427" class="node" />
        <geom name="link471" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P426_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_458r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_470" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P426_c1" class="node" />
          <geom name="link470" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N39" pos="130.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N39_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N39_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N39_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N39" class="node" />
      <geom name="pivot39" class="pivot" />
      <body name="P182" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_144" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P182" class="node" />
        <geom name="link144" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P183" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_140" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_145" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P183" class="node" />
          <geom name="link145" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P325" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_109" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_335" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P325" class="node" />
        <geom name="link335" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P324" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_327r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_334" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P324" class="node" />
          <geom name="link334" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N38" pos="130.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N38_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N38_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N38_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N38" class="node" />
      <geom name="pivot38" class="pivot" />
      <body name="P169" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_127" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P169" class="node" />
        <geom name="link127" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P168" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_123r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_126" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P168" class="node" />
          <geom name="link126" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P170" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_124" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_128" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P170" class="node" />
        <geom name="link128" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P171" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_125" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_129" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P171" class="node" />
          <geom name="link129" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P337" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_106r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_351" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P337" class="node" />
        <geom name="link351" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P336" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_342r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_350" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P336" class="node" />
          <geom name="link350" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P338" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_107" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_352" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P338" class="node" />
        <geom name="link352" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P339" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_344" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_353" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P339" class="node" />
          <geom name="link353" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N37" pos="130.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N37_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N37_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N37_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N37" class="node" />
      <geom name="pivot37" class="pivot" />
      <body name="P157" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_111" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P157" class="node" />
        <geom name="link111" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P156" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_108r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_110" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P156" class="node" />
          <geom name="link110" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P158" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_109" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_112" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P158" class="node" />
        <geom name="link112" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P159" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_110" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_113" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P159" class="node" />
          <geom name="link113" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P349" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_102r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_367" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P349" class="node" />
        <geom name="link367" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P348" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_357r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_366" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P348" class="node" />
          <geom name="link366" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P350" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_103" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_368" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P350" class="node" />
        <geom name="link368" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P351" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_359" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_369" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P351" class="node" />
          <geom name="link369" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N36" pos="130.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N36_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N36_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N36_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N36" class="node" />
      <geom name="pivot36" class="pivot" />
      <body name="P145" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_95" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P145" class="node" />
        <geom name="link95" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P144" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_93r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_94" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P144" class="node" />
          <geom name="link94" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P362" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_100" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_384" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P362" class="node" />
        <geom name="link384" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P363" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_374" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_385" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P363" class="node" />
          <geom name="link385" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N60" pos="208.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N60_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N60_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N60_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N60" class="node" />
      <geom name="pivot60" class="pivot" />
      <body name="P236" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_216" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P236" class="node" />
        <geom name="link216" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P237" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_210" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_217" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P237" class="node" />
          <geom name="link217" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P379" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_175" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_407" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P379" class="node" />
        <geom name="link407" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P378" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_396r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_406" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P378" class="node" />
          <geom name="link406" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N59" pos="208.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N59_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N59_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N59_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N59" class="node" />
      <geom name="pivot59" class="pivot" />
      <body name="P223" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_199" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P223" class="node" />
        <geom name="link199" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P222" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_192r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_198" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P222" class="node" />
          <geom name="link198" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P224" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_193" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_200" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P224" class="node" />
        <geom name="link200" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P225" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_194" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_201" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P225" class="node" />
          <geom name="link201" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P391" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_172r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_423" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P391" class="node" />
        <geom name="link423" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P390" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_411r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_422" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P390" class="node" />
          <geom name="link422" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P392" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_173" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_424" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P392" class="node" />
        <geom name="link424" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P393" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_413" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_425" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P393" class="node" />
          <geom name="link425" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N58" pos="208.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N58_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N58_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N58_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N58" class="node" />
      <geom name="pivot58" class="pivot" />
      <body name="P211" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_183" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P211" class="node" />
        <geom name="link183" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P210" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_177r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_182" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P210" class="node" />
          <geom name="link182" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P212" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_178" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_184" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P212" class="node" />
        <geom name="link184" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P213" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_179" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_185" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P213" class="node" />
          <geom name="link185" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P403" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_168r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_439" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P403" class="node" />
        <geom name="link439" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P402" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_426r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_438" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P402" class="node" />
          <geom name="link438" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P404" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_169" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_440" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P404" class="node" />
        <geom name="link440" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P405" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_428" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_441" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P405" class="node" />
          <geom name="link441" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N57" pos="208.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N57_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N57_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N57_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N57" class="node" />
      <geom name="pivot57" class="pivot" />
      <body name="P199" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_167" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P199" class="node" />
        <geom name="link167" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P198" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_162r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_166" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P198" class="node" />
          <geom name="link166" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P416" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_166" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_456" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P416" class="node" />
        <geom name="link456" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P417" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_444" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_457" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P417" class="node" />
          <geom name="link457" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N69" pos="247.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N69_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N69_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N69_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N69" class="node" />
      <geom name="pivot69" class="pivot" />
      <body name="P244" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_227" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P244" class="node" />
        <geom name="link227" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P243" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_220r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_226" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P243" class="node" />
          <geom name="link226" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P245" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_221" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_228" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P245" class="node" />
        <geom name="link228" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P246" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_222" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_229" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P246" class="node" />
          <geom name="link229" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P424" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_203r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_467" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P424" class="node" />
        <geom name="link467" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P423" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_454r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_466" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P423" class="node" />
          <geom name="link466" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P425" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_204" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_468" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P425" class="node" />
        <geom name="link468" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P426" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_456" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_469" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P426" class="node" />
          <geom name="link469" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N62" pos="221.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N62_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N62_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N62_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N62" class="node" />
      <geom name="pivot62" class="pivot" />
      <body name="P226" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_203" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P226" class="node" />
        <geom name="link203" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P225_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_196r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_202" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P225_c1" class="node" />
          <geom name="link202" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P227" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_197" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_204" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P227" class="node" />
        <geom name="link204" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P228" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_198" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_205" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P228" class="node" />
          <geom name="link205" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P406" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_181r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_443" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P406" class="node" />
        <geom name="link443" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P405_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_430r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_442" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P405_c1" class="node" />
          <geom name="link442" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P407" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_182" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_444" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P407" class="node" />
        <geom name="link444" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P408" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_432" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_445" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P408" class="node" />
          <geom name="link445" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N68" pos="247.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N68_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N68_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N68_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N68" class="node" />
      <geom name="pivot68" class="pivot" />
      <body name="P232" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_211" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P232" class="node" />
        <geom name="link211" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P231" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_204r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_210" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P231" class="node" />
          <geom name="link210" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P233" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_205" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_212" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P233" class="node" />
        <geom name="link212" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P234_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_206" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_213" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P234_c1" class="node" />
          <geom name="link213" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P430" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_199r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_475" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P430" class="node" />
        <geom name="link475" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P429" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_462r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_474" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P429" class="node" />
          <geom name="link474" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P431" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_200" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_476" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P431" class="node" />
        <geom name="link476" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P432_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_464" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_477" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P432_c1" class="node" />
          <geom name="link477" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N65" pos="234.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N65_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N65_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N65_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N65" class="node" />
      <geom name="pivot65" class="pivot" />
      <body name="P229" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_207" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P229" class="node" />
        <geom name="link207" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P228_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_200r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_206" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P228_c1" class="node" />
          <geom name="link206" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P230" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_201" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_208" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P230" class="node" />
        <geom name="link208" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P231_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_202" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_209" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P231_c1" class="node" />
          <geom name="link209" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P421" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_190r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_463" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P421" class="node" />
        <geom name="link463" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P420" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_450r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_462" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P420" class="node" />
          <geom name="link462" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P422" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_191" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_464" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P422" class="node" />
        <geom name="link464" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P423_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_452" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_465" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P423_c1" class="node" />
          <geom name="link465" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N64" pos="234.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N64_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N64_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N64_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N64" class="node" />
      <geom name="pivot64" class="pivot" />
      <body name="P217" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_191" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P217" class="node" />
        <geom name="link191" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P216" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_185r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_190" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P216" class="node" />
          <geom name="link190" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P428" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_188" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_472" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P428" class="node" />
        <geom name="link472" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P429_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_460" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_473" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P429_c1" class="node" />
          <geom name="link473" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N61" pos="221.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N61_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N61_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N61_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N61" class="node" />
      <geom name="pivot61" class="pivot" />
      <body name="P214" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_187" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P214" class="node" />
        <geom name="link187" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P213_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_181r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_186" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P213_c1" class="node" />
          <geom name="link186" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P215" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_182" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_188" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P215" class="node" />
        <geom name="link188" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P216_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_183" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_189" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P216_c1" class="node" />
          <geom name="link189" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P418" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_177r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_459" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P418" class="node" />
        <geom name="link459" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P417_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_446r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_458" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P417_c1" class="node" />
          <geom name="link458" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P419" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_178" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_460" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P419" class="node" />
        <geom name="link460" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P420_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_448" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_461" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P420_c1" class="node" />
          <geom name="link461" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N70" pos="247.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N70_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N70_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N70_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N70" class="node" />
      <geom name="pivot70" class="pivot" />
      <body name="P250" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_235" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P250" class="node" />
        <geom name="link235" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P249" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_228r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_234" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P249" class="node" />
          <geom name="link234" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P251" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_229" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_236" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P251" class="node" />
        <geom name="link236" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P252_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_230" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_237" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P252_c1" class="node" />
          <geom name="link237" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P412" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_207r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_451" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P412" class="node" />
        <geom name="link451" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P411" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_438r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_450" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P411" class="node" />
          <geom name="link450" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P413" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_208" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_452" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P413" class="node" />
        <geom name="link452" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P414_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_440" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_453" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P414_c1" class="node" />
          <geom name="link453" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N67" pos="234.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N67_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N67_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N67_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N67" class="node" />
      <geom name="pivot67" class="pivot" />
      <body name="P248" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_232" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P248" class="node" />
        <geom name="link232" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P249_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_226" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_233" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P249_c1" class="node" />
          <geom name="link233" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P397" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_197" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_431" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P397" class="node" />
        <geom name="link431" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P396" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_419r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_430" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P396" class="node" />
          <geom name="link430" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N66" pos="234.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N66_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N66_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N66_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N66" class="node" />
      <geom name="pivot66" class="pivot" />
      <body name="P241" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_223" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P241" class="node" />
        <geom name="link223" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P240" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_216r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_222" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P240" class="node" />
          <geom name="link222" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P242" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_217" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_224" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P242" class="node" />
        <geom name="link224" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P243_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_218" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_225" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P243_c1" class="node" />
          <geom name="link225" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P409" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_194r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_447" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P409" class="node" />
        <geom name="link447" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P408_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_434r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_446" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P408_c1" class="node" />
          <geom name="link446" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P410" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_195" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_448" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P410" class="node" />
        <geom name="link448" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P411_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_436" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_449" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P411_c1" class="node" />
          <geom name="link449" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N63" pos="221.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N63_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N63_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N63_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N63" class="node" />
      <geom name="pivot63" class="pivot" />
      <body name="P238" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_219" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P238" class="node" />
        <geom name="link219" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P237_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_212r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_218" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P237_c1" class="node" />
          <geom name="link218" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P239" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_213" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_220" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P239" class="node" />
        <geom name="link220" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P240_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_214" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_221" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P240_c1" class="node" />
          <geom name="link221" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P394" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_185r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_427" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P394" class="node" />
        <geom name="link427" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P393_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_415r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_426" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P393_c1" class="node" />
          <geom name="link426" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P395" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_186" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_428" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P395" class="node" />
        <geom name="link428" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P396_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_417" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_429" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P396_c1" class="node" />
          <geom name="link429" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N55" pos="195.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N55_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N55_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N55_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N55" class="node" />
      <geom name="pivot55" class="pivot" />
      <body name="P208" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_179" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P208" class="node" />
        <geom name="link179" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P207" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_173r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_178" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P207" class="node" />
          <geom name="link178" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P209" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_174" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_180" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P209" class="node" />
        <geom name="link180" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P210_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_175" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_181" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P210_c1" class="node" />
          <geom name="link181" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P388" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_159r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_419" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P388" class="node" />
        <geom name="link419" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P387" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_407r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_418" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P387" class="node" />
          <geom name="link418" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P389" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_160" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_420" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P389" class="node" />
        <geom name="link420" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P390_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_409" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_421" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P390_c1" class="node" />
          <geom name="link421" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N48" pos="169.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N48_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N48_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N48_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N48" class="node" />
      <geom name="pivot48" class="pivot" />
      <body name="P190" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_155" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P190" class="node" />
        <geom name="link155" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P189" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_150r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_154" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P189" class="node" />
          <geom name="link154" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P191" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_151" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_156" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P191" class="node" />
        <geom name="link156" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P192" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_152" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_157" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P192" class="node" />
          <geom name="link157" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P370" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_137r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_395" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P370" class="node" />
        <geom name="link395" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P369" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_384r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_394" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P369" class="node" />
          <geom name="link394" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P371" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_138" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_396" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P371" class="node" />
        <geom name="link396" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P372" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_386" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_397" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P372" class="node" />
          <geom name="link397" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N41" pos="143.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N41_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N41_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N41_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N41" class="node" />
      <geom name="pivot41" class="pivot" />
      <body name="P172" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_131" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P172" class="node" />
        <geom name="link131" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P171_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_127r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_130" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P171_c1" class="node" />
          <geom name="link130" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P173" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_128" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_132" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P173" class="node" />
        <geom name="link132" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P174" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_129" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_133" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P174" class="node" />
          <geom name="link133" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P352" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_115r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_371" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P352" class="node" />
        <geom name="link371" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P351_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_361r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_370" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P351_c1" class="node" />
          <geom name="link370" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P353" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_116" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_372" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P353" class="node" />
        <geom name="link372" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P354" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_363" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_373" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P354" class="node" />
          <geom name="link373" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N47" pos="169.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N47_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N47_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N47_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N47" class="node" />
      <geom name="pivot47" class="pivot" />
      <body name="P178" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_139" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P178" class="node" />
        <geom name="link139" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P177" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_135r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_138" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P177" class="node" />
          <geom name="link138" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P179" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_136" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_140" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P179" class="node" />
        <geom name="link140" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P180" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_137" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_141" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P180" class="node" />
          <geom name="link141" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P382" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_133r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_411" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P382" class="node" />
        <geom name="link411" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P381" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_399r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_410" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P381" class="node" />
          <geom name="link410" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P383" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_134" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_412" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P383" class="node" />
        <geom name="link412" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P384" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_401" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_413" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P384" class="node" />
          <geom name="link413" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N54" pos="195.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N54_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N54_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N54_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N54" class="node" />
      <geom name="pivot54" class="pivot" />
      <body name="P196" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_163" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P196" class="node" />
        <geom name="link163" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P195" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_158r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_162" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P195" class="node" />
          <geom name="link162" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P197" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_159" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_164" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P197" class="node" />
        <geom name="link164" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P198_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_160" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_165" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P198_c1" class="node" />
          <geom name="link165" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P400" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_155r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_435" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P400" class="node" />
        <geom name="link435" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P399" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_422r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_434" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P399" class="node" />
          <geom name="link434" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P401" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_156" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_436" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P401" class="node" />
        <geom name="link436" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P402_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_424" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_437" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P402_c1" class="node" />
          <geom name="link437" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N51" pos="182.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N51_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N51_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N51_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N51" class="node" />
      <geom name="pivot51" class="pivot" />
      <body name="P193" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_159" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P193" class="node" />
        <geom name="link159" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P192_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_154r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_158" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P192_c1" class="node" />
          <geom name="link158" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P194" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_155" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_160" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P194" class="node" />
        <geom name="link160" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P195_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_156" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_161" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P195_c1" class="node" />
          <geom name="link161" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P385" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_146r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_415" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P385" class="node" />
        <geom name="link415" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P384_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_403r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_414" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P384_c1" class="node" />
          <geom name="link414" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P386" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_147" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_416" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P386" class="node" />
        <geom name="link416" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P387_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_405" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_417" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P387_c1" class="node" />
          <geom name="link417" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N50" pos="182.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N50_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N50_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N50_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N50" class="node" />
      <geom name="pivot50" class="pivot" />
      <body name="P181" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_143" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P181" class="node" />
        <geom name="link143" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P180_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_139r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_142" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P180_c1" class="node" />
          <geom name="link142" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P398" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_144" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_432" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P398" class="node" />
        <geom name="link432" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P399_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_420" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_433" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P399_c1" class="node" />
          <geom name="link433" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N44" pos="156.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N44_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N44_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N44_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N44" class="node" />
      <geom name="pivot44" class="pivot" />
      <body name="P175" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_135" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P175" class="node" />
        <geom name="link135" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P174_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_131r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_134" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P174_c1" class="node" />
          <geom name="link134" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P176" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_132" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_136" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P176" class="node" />
        <geom name="link136" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P177_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_133" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_137" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P177_c1" class="node" />
          <geom name="link137" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P367" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_124r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_391" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P367" class="node" />
        <geom name="link391" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P366" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_380r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_390" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P366" class="node" />
          <geom name="link390" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P368" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_125" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_392" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P368" class="node" />
        <geom name="link392" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P369_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_382" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_393" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P369_c1" class="node" />
          <geom name="link393" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N43" pos="156.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N43_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N43_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N43_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N43" class="node" />
      <geom name="pivot43" class="pivot" />
      <body name="P163" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_119" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P163" class="node" />
        <geom name="link119" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P162" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_116r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_118" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P162" class="node" />
          <geom name="link118" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P380" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_122" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_408" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P380" class="node" />
        <geom name="link408" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P381_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_397" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_409" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P381_c1" class="node" />
          <geom name="link409" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N40" pos="143.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N40_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N40_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N40_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N40" class="node" />
      <geom name="pivot40" class="pivot" />
      <body name="P160" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_115" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P160" class="node" />
        <geom name="link115" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P159_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_112r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_114" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P159_c1" class="node" />
          <geom name="link114" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P161" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_113" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_116" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P161" class="node" />
        <geom name="link116" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P162_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_114" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_117" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P162_c1" class="node" />
          <geom name="link117" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P364" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_111r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_387" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P364" class="node" />
        <geom name="link387" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P363_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_376r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_386" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P363_c1" class="node" />
          <geom name="link386" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P365" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_112" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_388" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P365" class="node" />
        <geom name="link388" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P366_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_378" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_389" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P366_c1" class="node" />
          <geom name="link389" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N49" pos="169.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N49_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N49_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N49_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N49" class="node" />
      <geom name="pivot49" class="pivot" />
      <body name="P202" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_171" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P202" class="node" />
        <geom name="link171" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P201" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_165r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_170" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P201" class="node" />
          <geom name="link170" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P203" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_166" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_172" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P203" class="node" />
        <geom name="link172" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P204" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_167" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_173" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P204" class="node" />
          <geom name="link173" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P358" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_141r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_379" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P358" class="node" />
        <geom name="link379" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P357" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_369r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_378" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P357" class="node" />
          <geom name="link378" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P359" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_142" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_380" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P359" class="node" />
        <geom name="link380" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P360" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_371" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_381" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P360" class="node" />
          <geom name="link381" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N56" pos="195.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N56_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N56_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N56_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N56" class="node" />
      <geom name="pivot56" class="pivot" />
      <body name="P220" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_195" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P220" class="node" />
        <geom name="link195" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P219" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_188r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_194" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P219" class="node" />
          <geom name="link194" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P221" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_189" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_196" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P221" class="node" />
        <geom name="link196" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P222_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_190" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_197" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P222_c1" class="node" />
          <geom name="link197" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P376" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_163r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_403" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P376" class="node" />
        <geom name="link403" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P375" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_392r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_402" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P375" class="node" />
          <geom name="link402" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P377" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_164" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_404" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P377" class="node" />
        <geom name="link404" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P378_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_394" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_405" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P378_c1" class="node" />
          <geom name="link405" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N53" pos="182.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N53_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N53_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N53_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N53" class="node" />
      <geom name="pivot53" class="pivot" />
      <body name="P218" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_192" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P218" class="node" />
        <geom name="link192" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P219_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_186" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_193" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P219_c1" class="node" />
          <geom name="link193" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P361" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_153" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_383" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P361" class="node" />
        <geom name="link383" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P360_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_373r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_382" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P360_c1" class="node" />
          <geom name="link382" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N52" pos="182.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N52_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N52_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N52_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N52" class="node" />
      <geom name="pivot52" class="pivot" />
      <body name="P205" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_175" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P205" class="node" />
        <geom name="link175" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P204_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_169r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_174" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P204_c1" class="node" />
          <geom name="link174" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P206" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_170" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_176" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P206" class="node" />
        <geom name="link176" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P207_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_171" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_177" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P207_c1" class="node" />
          <geom name="link177" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P373" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_150r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_399" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P373" class="node" />
        <geom name="link399" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P372_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_388r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_398" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P372_c1" class="node" />
          <geom name="link398" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P374" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_151" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_400" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P374" class="node" />
        <geom name="link400" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P375_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_390" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_401" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P375_c1" class="node" />
          <geom name="link401" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N46" pos="156.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N46_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N46_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N46_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N46" class="node" />
      <geom name="pivot46" class="pivot" />
      <body name="P200" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_168" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P200" class="node" />
        <geom name="link168" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P201_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_163" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_169" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P201_c1" class="node" />
          <geom name="link169" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P343" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_131" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_359" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P343" class="node" />
        <geom name="link359" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P342" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_350r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_358" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P342" class="node" />
          <geom name="link358" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N45" pos="156.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N45_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N45_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N45_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N45" class="node" />
      <geom name="pivot45" class="pivot" />
      <body name="P187" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_151" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P187" class="node" />
        <geom name="link151" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P186" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_146r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_150" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P186" class="node" />
          <geom name="link150" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P188" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_147" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_152" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P188" class="node" />
        <geom name="link152" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P189_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_148" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_153" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P189_c1" class="node" />
          <geom name="link153" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P355" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_128r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_375" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P355" class="node" />
        <geom name="link375" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P354_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_365r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_374" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P354_c1" class="node" />
          <geom name="link374" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P356" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_129" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_376" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P356" class="node" />
        <geom name="link376" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P357_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_367" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_377" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P357_c1" class="node" />
          <geom name="link377" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N42" pos="143.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N42_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N42_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N42_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N42" class="node" />
      <geom name="pivot42" class="pivot" />
      <body name="P184" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_147" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P184" class="node" />
        <geom name="link147" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P183_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_142r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_146" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P183_c1" class="node" />
          <geom name="link146" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P185" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_143" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_148" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P185" class="node" />
        <geom name="link148" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P186_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_144" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_149" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P186_c1" class="node" />
          <geom name="link149" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P340" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_119r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_355" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P340" class="node" />
        <geom name="link355" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P339_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_346r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_354" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P339_c1" class="node" />
          <geom name="link354" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P341" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_120" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_356" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P341" class="node" />
        <geom name="link356" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P342_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_348" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_357" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P342_c1" class="node" />
          <geom name="link357" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N21" pos="65.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N21_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N21_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N21_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N21" class="node" />
      <geom name="pivot21" class="pivot" />
      <body name="P130" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_75" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P130" class="node" />
        <geom name="link75" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P129" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_73r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_74" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P129" class="node" />
          <geom name="link74" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P131" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_74" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_76" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P131" class="node" />
        <geom name="link76" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P132" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_75" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_77" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P132" class="node" />
          <geom name="link77" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P268" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_53r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_259" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P268" class="node" />
        <geom name="link259" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P267" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_252r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_258" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P267" class="node" />
          <geom name="link258" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P269" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_54" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_260" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P269" class="node" />
        <geom name="link260" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P270" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_254" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_261" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P270" class="node" />
          <geom name="link261" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N20" pos="65.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N20_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N20_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N20_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N20" class="node" />
      <geom name="pivot20" class="pivot" />
      <body name="P118" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_59" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P118" class="node" />
        <geom name="link59" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P117" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_58r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_58" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P117" class="node" />
          <geom name="link58" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P119" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_59" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_60" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P119" class="node" />
        <geom name="link60" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P120" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_60" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_61" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P120" class="node" />
          <geom name="link61" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P298" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_49r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_299" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P298" class="node" />
        <geom name="link299" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P297" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_292r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_298" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P297" class="node" />
          <geom name="link298" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P299" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_50" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_300" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P299" class="node" />
        <geom name="link300" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P300" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_294" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_301" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P300" class="node" />
          <geom name="link301" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N19" pos="65.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N19_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N19_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N19_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N19" class="node" />
      <geom name="pivot19" class="pivot" />
      <body name="P106" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_43" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P106" class="node" />
        <geom name="link43" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P105" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_42r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_42" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P105" class="node" />
          <geom name="link42" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P107" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_43" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_44" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P107" class="node" />
        <geom name="link44" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P108" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_44" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_45" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P108" class="node" />
          <geom name="link45" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P310" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_45r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_315" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P310" class="node" />
        <geom name="link315" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P309" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_307r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_314" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P309" class="node" />
          <geom name="link314" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P311" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_46" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_316" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P311" class="node" />
        <geom name="link316" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P312" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_309" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_317" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P312" class="node" />
          <geom name="link317" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N34" pos="117.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N34_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N34_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N34_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N34" class="node" />
      <geom name="pivot34" class="pivot" />
      <body name="P154" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_107" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P154" class="node" />
        <geom name="link107" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P153" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_104r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_106" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P153" class="node" />
          <geom name="link106" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P155" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_105" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_108" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P155" class="node" />
        <geom name="link108" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P156_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_106" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_109" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P156_c1" class="node" />
          <geom name="link109" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P334" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_93r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_347" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P334" class="node" />
        <geom name="link347" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P333" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_338r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_346" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P333" class="node" />
          <geom name="link346" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P335" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_94" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_348" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P335" class="node" />
        <geom name="link348" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P336_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_340" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_349" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P336_c1" class="node" />
          <geom name="link349" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N27" pos="91.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N27_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N27_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N27_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N27" class="node" />
      <geom name="pivot27" class="pivot" />
      <body name="P136" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_83" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P136" class="node" />
        <geom name="link83" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P135" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_81r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_82" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P135" class="node" />
          <geom name="link82" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P137" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_82" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_84" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P137" class="node" />
        <geom name="link84" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P138" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_83" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_85" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P138" class="node" />
          <geom name="link85" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P316" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_71r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_323" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P316" class="node" />
        <geom name="link323" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P315" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_315r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_322" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P315" class="node" />
          <geom name="link322" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P317" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_72" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_324" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P317" class="node" />
        <geom name="link324" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P318" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_317" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_325" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P318" class="node" />
          <geom name="link325" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N33" pos="117.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N33_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N33_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N33_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N33" class="node" />
      <geom name="pivot33" class="pivot" />
      <body name="P142" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_91" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P142" class="node" />
        <geom name="link91" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P141" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_89r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_90" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P141" class="node" />
          <geom name="link90" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P143" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_90" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_92" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P143" class="node" />
        <geom name="link92" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P144_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_91" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_93" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P144_c1" class="node" />
          <geom name="link93" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P346" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_89r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_363" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P346" class="node" />
        <geom name="link363" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P345" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_353r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_362" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P345" class="node" />
          <geom name="link362" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P347" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_90" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_364" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P347" class="node" />
        <geom name="link364" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P348_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_355" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_365" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P348_c1" class="node" />
          <geom name="link365" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N30" pos="104.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N30_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N30_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N30_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N30" class="node" />
      <geom name="pivot30" class="pivot" />
      <body name="P139" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_87" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P139" class="node" />
        <geom name="link87" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P138_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_85r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_86" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P138_c1" class="node" />
          <geom name="link86" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P140" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_86" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_88" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P140" class="node" />
        <geom name="link88" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P141_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_87" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_89" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P141_c1" class="node" />
          <geom name="link89" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P331" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_80r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_343" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P331" class="node" />
        <geom name="link343" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P330" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_334r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_342" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P330" class="node" />
          <geom name="link342" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P332" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_81" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_344" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P332" class="node" />
        <geom name="link344" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P333_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_336" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_345" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P333_c1" class="node" />
          <geom name="link345" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N29" pos="104.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N29_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N29_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N29_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N29" class="node" />
      <geom name="pivot29" class="pivot" />
      <body name="P127" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_71" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P127" class="node" />
        <geom name="link71" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P126" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_70r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_70" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P126" class="node" />
          <geom name="link70" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P344" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_78" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_360" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P344" class="node" />
        <geom name="link360" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P345_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_351" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_361" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P345_c1" class="node" />
          <geom name="link361" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N26" pos="91.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N26_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N26_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N26_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N26" class="node" />
      <geom name="pivot26" class="pivot" />
      <body name="P124" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_67" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P124" class="node" />
        <geom name="link67" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P123" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_66r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_66" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P123" class="node" />
          <geom name="link66" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P125" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_67" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_68" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P125" class="node" />
        <geom name="link68" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P126_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_68" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_69" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P126_c1" class="node" />
          <geom name="link69" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P328" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_67r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_339" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P328" class="node" />
        <geom name="link339" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P327" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_330r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_338" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P327" class="node" />
          <geom name="link338" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P329" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_68" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_340" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P329" class="node" />
        <geom name="link340" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P330_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_332" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_341" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P330_c1" class="node" />
          <geom name="link341" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N23" pos="78.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N23_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N23_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N23_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N23" class="node" />
      <geom name="pivot23" class="pivot" />
      <body name="P121" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_63" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P121" class="node" />
        <geom name="link63" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P120_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_62r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_62" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P120_c1" class="node" />
          <geom name="link62" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P122" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_63" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_64" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P122" class="node" />
        <geom name="link64" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P123_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_64" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_65" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P123_c1" class="node" />
          <geom name="link65" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P313" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_58r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_319" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P313" class="node" />
        <geom name="link319" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P312_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_311r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_318" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P312_c1" class="node" />
          <geom name="link318" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P314" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_59" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_320" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P314" class="node" />
        <geom name="link320" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P315_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_313" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_321" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P315_c1" class="node" />
          <geom name="link321" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N22" pos="78.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N22_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N22_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N22_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N22" class="node" />
      <geom name="pivot22" class="pivot" />
      <body name="P109" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_47" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P109" class="node" />
        <geom name="link47" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P108_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_46r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_46" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P108_c1" class="node" />
          <geom name="link46" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P326" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_56" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_336" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P326" class="node" />
        <geom name="link336" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P327_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_328" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_337" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P327_c1" class="node" />
          <geom name="link337" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N35" pos="117.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N35_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N35_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N35_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N35" class="node" />
      <geom name="pivot35" class="pivot" />
      <body name="P166" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_123" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P166" class="node" />
        <geom name="link123" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P165" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_119r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_122" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P165" class="node" />
          <geom name="link122" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P167" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_120" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_124" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P167" class="node" />
        <geom name="link124" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P168_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_121" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_125" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P168_c1" class="node" />
          <geom name="link125" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P322" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_97r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_331" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P322" class="node" />
        <geom name="link331" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P321" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_323r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_330" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P321" class="node" />
          <geom name="link330" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P323" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_98" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_332" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P323" class="node" />
        <geom name="link332" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P324_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_325" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_333" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P324_c1" class="node" />
          <geom name="link333" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N32" pos="104.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N32_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N32_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N32_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N32" class="node" />
      <geom name="pivot32" class="pivot" />
      <body name="P164" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_120" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P164" class="node" />
        <geom name="link120" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P165_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_117" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_121" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P165_c1" class="node" />
          <geom name="link121" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P307" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_87" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_311" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P307" class="node" />
        <geom name="link311" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P306" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_304r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_310" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P306" class="node" />
          <geom name="link310" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N31" pos="104.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N31_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N31_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N31_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N31" class="node" />
      <geom name="pivot31" class="pivot" />
      <body name="P151" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_103" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P151" class="node" />
        <geom name="link103" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P150" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_100r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_102" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P150" class="node" />
          <geom name="link102" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P152" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_101" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_104" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P152" class="node" />
        <geom name="link104" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P153_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_102" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_105" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P153_c1" class="node" />
          <geom name="link105" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P319" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_84r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_327" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P319" class="node" />
        <geom name="link327" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P318_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_319r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_326" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P318_c1" class="node" />
          <geom name="link326" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P320" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_85" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_328" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P320" class="node" />
        <geom name="link328" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P321_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_321" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_329" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P321_c1" class="node" />
          <geom name="link329" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N28" pos="91.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N28_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N28_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N28_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N28" class="node" />
      <geom name="pivot28" class="pivot" />
      <body name="P148" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_99" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P148" class="node" />
        <geom name="link99" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P147" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_96r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_98" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P147" class="node" />
          <geom name="link98" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P149" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_97" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_100" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P149" class="node" />
        <geom name="link100" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P150_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_98" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_101" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P150_c1" class="node" />
          <geom name="link101" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P304" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_75r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_307" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P304" class="node" />
        <geom name="link307" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P303" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_300r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_306" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P303" class="node" />
          <geom name="link306" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P305" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_76" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_308" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P305" class="node" />
        <geom name="link308" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P306_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_302" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_309" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P306_c1" class="node" />
          <geom name="link309" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N25" pos="78.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N25_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N25_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N25_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N25" class="node" />
      <geom name="pivot25" class="pivot" />
      <body name="P146" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_96" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P146" class="node" />
        <geom name="link96" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P147_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_94" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_97" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P147_c1" class="node" />
          <geom name="link97" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P271" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_65" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_263" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P271" class="node" />
        <geom name="link263" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P270_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_256r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_262" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P270_c1" class="node" />
          <geom name="link262" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N24" pos="78.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N24_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N24_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N24_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N24" class="node" />
      <geom name="pivot24" class="pivot" />
      <body name="P133" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_79" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P133" class="node" />
        <geom name="link79" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P132_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_77r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_78" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P132_c1" class="node" />
          <geom name="link78" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P134" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_78" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_80" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P134" class="node" />
        <geom name="link80" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P135_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_79" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_81" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P135_c1" class="node" />
          <geom name="link81" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P301" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_62r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_303" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P301" class="node" />
        <geom name="link303" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P300_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_296r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_302" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P300_c1" class="node" />
          <geom name="link302" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P302" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_63" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_304" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P302" class="node" />
        <geom name="link304" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P303_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_298" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_305" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P303_c1" class="node" />
          <geom name="link305" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N13" pos="39.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N13_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N13_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N13_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N13" class="node" />
      <geom name="pivot13" class="pivot" />
      <body name="P100" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_35" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P100" class="node" />
        <geom name="link35" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P99" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_34r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_34" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P99" class="node" />
          <geom name="link34" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P101" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_35" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_36" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P101" class="node" />
        <geom name="link36" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P102" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_36" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_37" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P102" class="node" />
          <geom name="link37" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P262" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_27r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_251" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P262" class="node" />
        <geom name="link251" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P261" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_244r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_250" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P261" class="node" />
          <geom name="link250" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P263" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_28" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_252" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P263" class="node" />
        <geom name="link252" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P264" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_246" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_253" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P264" class="node" />
          <geom name="link253" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N6" pos="13.0 0.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N6_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N6_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N6_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N6" class="node" />
      <geom name="pivot6" class="pivot" />
      <body name="P82" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_11" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P82" class="node" />
        <geom name="link11" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P81" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_10r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_10" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P81" class="node" />
          <geom name="link10" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P83" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_11" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_12" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P83" class="node" />
        <geom name="link12" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P84" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_12" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_13" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P84" class="node" />
          <geom name="link13" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P274" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_5r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_267" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P274" class="node" />
        <geom name="link267" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P273" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_260r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_266" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P273" class="node" />
          <geom name="link266" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P275" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_6" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_268" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P275" class="node" />
        <geom name="link268" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P276" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_262" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_269" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P276" class="node" />
          <geom name="link269" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N9" pos="26.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N9_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N9_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N9_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N9" class="node" />
      <geom name="pivot9" class="pivot" />
      <body name="P85" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_15" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P85" class="node" />
        <geom name="link15" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P84_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_14r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_14" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P84_c1" class="node" />
          <geom name="link14" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P86" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_15" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_16" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P86" class="node" />
        <geom name="link16" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P87" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_16" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_17" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P87" class="node" />
          <geom name="link17" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P259" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_14r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_247" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P259" class="node" />
        <geom name="link247" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P258" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_240r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_246" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P258" class="node" />
          <geom name="link246" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P260" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_15" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_248" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P260" class="node" />
        <geom name="link248" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P261_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_242" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_249" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P261_c1" class="node" />
          <geom name="link249" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N8" pos="26.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N8_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N8_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N8_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N8" class="node" />
      <geom name="pivot8" class="pivot" />
      <body name="P79" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_7" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P79" class="node" />
        <geom name="link7" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P78" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_6r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_6" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P78" class="node" />
          <geom name="link6" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P290" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_12" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_288" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P290" class="node" />
        <geom name="link288" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P291" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_282" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_289" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P291" class="node" />
          <geom name="link289" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N16" pos="52.0 13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N16_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N16_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N16_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N16" class="node" />
      <geom name="pivot16" class="pivot" />
      <body name="P103" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_39" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P103" class="node" />
        <geom name="link39" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P102_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_38r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_38" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P102_c1" class="node" />
          <geom name="link38" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P104" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_39" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_40" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P104" class="node" />
        <geom name="link40" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P105_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_40" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_41" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P105_c1" class="node" />
          <geom name="link41" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P295" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_36r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_295" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P295" class="node" />
        <geom name="link295" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P294" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_288r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_294" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P294" class="node" />
          <geom name="link294" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P296" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_37" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_296" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P296" class="node" />
        <geom name="link296" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P297_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_290" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_297" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P297_c1" class="node" />
          <geom name="link297" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N15" pos="52.0 39.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N15_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N15_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N15_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N15" class="node" />
      <geom name="pivot15" class="pivot" />
      <body name="P91" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_23" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P91" class="node" />
        <geom name="link23" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P90" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_22r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_22" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P90" class="node" />
          <geom name="link22" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P308" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_34" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_312" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P308" class="node" />
        <geom name="link312" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P309_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_305" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_313" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P309_c1" class="node" />
          <geom name="link313" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N12" pos="39.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N12_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N12_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N12_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N12" class="node" />
      <geom name="pivot12" class="pivot" />
      <body name="P88" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_19" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P88" class="node" />
        <geom name="link19" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P87_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_18r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_18" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P87_c1" class="node" />
          <geom name="link18" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P89" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_19" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_20" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P89" class="node" />
        <geom name="link20" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P90_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_20" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_21" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P90_c1" class="node" />
          <geom name="link21" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P292" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_23r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_291" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P292" class="node" />
        <geom name="link291" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P291_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_284r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_290" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P291_c1" class="node" />
          <geom name="link290" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P293" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_24" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_292" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P293" class="node" />
        <geom name="link292" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P294_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_286" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_293" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P294_c1" class="node" />
          <geom name="link293" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N5" pos="13.0 26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N5_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N5_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N5_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N5" class="node" />
      <geom name="pivot5" class="pivot" />
      <body name="P76" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_3" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P76" class="node" />
        <geom name="link3" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P75" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_2r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_2" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P75" class="node" />
          <geom name="link2" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P77" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_3" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_4" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P77" class="node" />
        <geom name="link4" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P78_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_4" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_5" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P78_c1" class="node" />
          <geom name="link5" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P256" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_1r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_243" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P256" class="node" />
        <geom name="link243" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P255" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_236r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_242" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P255" class="node" />
          <geom name="link242" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P257" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_2" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_244" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P257" class="node" />
        <geom name="link244" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P258_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_238" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_245" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P258_c1" class="node" />
          <geom name="link245" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N11" pos="26.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N11_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N11_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N11_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N11" class="node" />
      <geom name="pivot11" class="pivot" />
      <body name="P110" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_48" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P110" class="node" />
        <geom name="link48" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P111" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_48" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_49" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P111" class="node" />
          <geom name="link49" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P289" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_21" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_287" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P289" class="node" />
        <geom name="link287" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P288" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_280r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_286" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P288" class="node" />
          <geom name="link286" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N10" pos="26.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N10_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N10_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N10_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N10" class="node" />
      <geom name="pivot10" class="pivot" />
      <body name="P97" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_31" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P97" class="node" />
        <geom name="link31" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P96" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_30r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_30" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P96" class="node" />
          <geom name="link30" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P98" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_31" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_32" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P98" class="node" />
        <geom name="link32" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P99_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_32" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_33" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P99_c1" class="node" />
          <geom name="link33" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P277" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_18r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_271" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P277" class="node" />
        <geom name="link271" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P276_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_264r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_270" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P276_c1" class="node" />
          <geom name="link270" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P278" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_19" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_272" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P278" class="node" />
        <geom name="link272" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P279" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_266" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_273" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P279" class="node" />
          <geom name="link273" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N18" pos="52.0 -39.0 0.0" quat="0.9238795325112867 0.0 0.0 0.3826834323650898">
      <joint name="N18_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N18_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N18_r" armature="0.40000000360000004" damping="0.00024 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N18" class="node" />
      <geom name="pivot18" class="pivot" />
      <body name="P128" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_72" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P128" class="node" />
        <geom name="link72" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P129_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_71" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_73" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P129_c1" class="node" />
          <geom name="link73" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P283" pos="-4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_43" stiffness="2.2 0.0 0.0" armature="3.78e-09" damping="0.000252 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_279" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P283" class="node" />
        <geom name="link279" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P282" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_272r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_278" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P282" class="node" />
          <geom name="link278" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N17" pos="52.0 -13.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N17_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N17_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N17_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N17" class="node" />
      <geom name="pivot17" class="pivot" />
      <body name="P115" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_55" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P115" class="node" />
        <geom name="link55" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P114" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_54r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_54" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P114" class="node" />
          <geom name="link54" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P116" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_55" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_56" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P116" class="node" />
        <geom name="link56" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P117_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_56" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_57" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P117_c1" class="node" />
          <geom name="link57" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P265" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_40r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_255" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P265" class="node" />
        <geom name="link255" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P264_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_248r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_254" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P264_c1" class="node" />
          <geom name="link254" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P266" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_41" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_256" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P266" class="node" />
        <geom name="link256" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P267_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_250" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_257" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P267_c1" class="node" />
          <geom name="link257" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N14" pos="39.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N14_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N14_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N14_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N14" class="node" />
      <geom name="pivot14" class="pivot" />
      <body name="P112" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_51" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P112" class="node" />
        <geom name="link51" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P111_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_50r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_50" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P111_c1" class="node" />
          <geom name="link50" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P113" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_51" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_52" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P113" class="node" />
        <geom name="link52" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P114_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_52" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_53" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P114_c1" class="node" />
          <geom name="link53" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P280" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_31r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_275" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P280" class="node" />
        <geom name="link275" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P279_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_268r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_274" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P279_c1" class="node" />
          <geom name="link274" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P281" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_32" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_276" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P281" class="node" />
        <geom name="link276" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P282_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_270" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_277" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P282_c1" class="node" />
          <geom name="link277" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
    <body name="N7" pos="13.0 -26.0 0.0" quat="0.38268343236508984 0.0 0.0 -0.9238795325112867">
      <joint name="N7_x" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N7_y" type="slide" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="0.0 1.0 0.0" pos="0.0 0.0 0.0" />
      <joint name="N7_r" armature="0.8000000072000001" damping="0.00048 0.0 0.0" pos="0.0 0.0 0.0" axis="0.0 0.0 1.0" />
      <geom name="node_N7" class="node" />
      <geom name="pivot7" class="pivot" />
      <body name="P94" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
        <joint name="a0_27" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P94" class="node" />
        <geom name="link27" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P93" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_26r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_26" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P93" class="node" />
          <geom name="link26" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P95" pos="-4.596194077712559 4.440892098500626e-16 0.0" quat="6.123233995736766e-17 0.0 0.0 1.0">
        <joint name="b1_27" stiffness="2.0 0.0 -0.3333333333333333" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_28" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P95" class="node" />
        <geom name="link28" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P96_c1" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_28" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_29" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P96_c1" class="node" />
          <geom name="link29" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P286" pos="-4.440892098500626e-16 -4.596194077712559 0.0" quat="-0.7071067811865475 0.0 0.0 0.7071067811865476">
        <joint name="s2_9r" stiffness="2.2 -0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_283" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P286" class="node" />
        <geom name="link283" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P285" pos="4.596194077712559 4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_276r" stiffness="2.0 -0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_282" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P285" class="node" />
          <geom name="link282" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
      <body name="P287" pos="4.440892098500626e-16 4.596194077712559 0.0" quat="0.7071067811865476 0.0 0.0 0.7071067811865475">
        <joint name="s2_10" stiffness="2.2 0.0 0.0" armature="7.56e-09" damping="0.000504 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
        <joint name="a0_284" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
        <geom name="node_P287" class="node" />
        <geom name="link284" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        <body name="P288_c1" pos="4.596194077712559 -4.440892098500626e-16 0.0" quat="1.0 0.0 0.0 0.0">
          <joint name="b1_278" stiffness="2.0 0.0 -0.3333333333333333" armature="3.6e-09" damping="0.00024 0.0 0.0" pos="-4.596194077712559 0.0 0.0" axis="0.0 0.0 1.0" />
          <joint name="a0_285" type="slide" stiffness="6.5 0.0 0.0" armature="5.85e-09" damping="0.00039 0.0 0.0" axis="1.0 0.0 0.0" pos="0.0 0.0 0.0" />
          <geom name="node_P288_c1" class="node" />
          <geom name="link285" class="link" size="0.5 2.2980970388562794" pos="-2.2980970388562794 0.0 -1.0" quat="0.7071067811865476 0.0 -0.7071067811865475 0.0" />
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="b1_1" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N5_r" coef="1" />
      <joint joint="b1_2r" coef="1" />
      <joint joint="b1_7" coef="-1" />
      <joint joint="b1_0" coef="-1" />
    </fixed>
    <fixed name="b1_5" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N8_r" coef="1" />
      <joint joint="b1_6r" coef="1" />
      <joint joint="N5_r" coef="-1" />
      <joint joint="b1_3" coef="-1" />
      <joint joint="b1_4" coef="-1" />
    </fixed>
    <fixed name="b1_9" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N6_r" coef="1" />
      <joint joint="b1_10r" coef="1" />
      <joint joint="b1_23" coef="-1" />
      <joint joint="b1_8" coef="-1" />
    </fixed>
    <fixed name="b1_13" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N9_r" coef="1" />
      <joint joint="b1_14r" coef="1" />
      <joint joint="N6_r" coef="-1" />
      <joint joint="b1_11" coef="-1" />
      <joint joint="b1_12" coef="-1" />
    </fixed>
    <fixed name="b1_17" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N12_r" coef="1" />
      <joint joint="b1_18r" coef="1" />
      <joint joint="N9_r" coef="-1" />
      <joint joint="b1_15" coef="-1" />
      <joint joint="b1_16" coef="-1" />
    </fixed>
    <fixed name="b1_21" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N15_r" coef="1" />
      <joint joint="b1_22r" coef="1" />
      <joint joint="N12_r" coef="-1" />
      <joint joint="b1_19" coef="-1" />
      <joint joint="b1_20" coef="-1" />
    </fixed>
    <fixed name="b1_25" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N7_r" coef="1" />
      <joint joint="b1_26r" coef="1" />
      <joint joint="b1_47" coef="-1" />
      <joint joint="b1_24" coef="-1" />
    </fixed>
    <fixed name="b1_29" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N10_r" coef="1" />
      <joint joint="b1_30r" coef="1" />
      <joint joint="N7_r" coef="-1" />
      <joint joint="b1_27" coef="-1" />
      <joint joint="b1_28" coef="-1" />
    </fixed>
    <fixed name="b1_33" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N13_r" coef="1" />
      <joint joint="b1_34r" coef="1" />
      <joint joint="N10_r" coef="-1" />
      <joint joint="b1_31" coef="-1" />
      <joint joint="b1_32" coef="-1" />
    </fixed>
    <fixed name="b1_37" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N16_r" coef="1" />
      <joint joint="b1_38r" coef="1" />
      <joint joint="N13_r" coef="-1" />
      <joint joint="b1_35" coef="-1" />
      <joint joint="b1_36" coef="-1" />
    </fixed>
    <fixed name="b1_41" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N19_r" coef="1" />
      <joint joint="b1_42r" coef="1" />
      <joint joint="N16_r" coef="-1" />
      <joint joint="b1_39" coef="-1" />
      <joint joint="b1_40" coef="-1" />
    </fixed>
    <fixed name="b1_45" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N22_r" coef="1" />
      <joint joint="b1_46r" coef="1" />
      <joint joint="N19_r" coef="-1" />
      <joint joint="b1_43" coef="-1" />
      <joint joint="b1_44" coef="-1" />
    </fixed>
    <fixed name="b1_49" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N14_r" coef="1" />
      <joint joint="b1_50r" coef="1" />
      <joint joint="N11_r" coef="-1" />
      <joint joint="b1_48" coef="-1" />
    </fixed>
    <fixed name="b1_53" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N17_r" coef="1" />
      <joint joint="b1_54r" coef="1" />
      <joint joint="N14_r" coef="-1" />
      <joint joint="b1_51" coef="-1" />
      <joint joint="b1_52" coef="-1" />
    </fixed>
    <fixed name="b1_57" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N20_r" coef="1" />
      <joint joint="b1_58r" coef="1" />
      <joint joint="N17_r" coef="-1" />
      <joint joint="b1_55" coef="-1" />
      <joint joint="b1_56" coef="-1" />
    </fixed>
    <fixed name="b1_61" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N23_r" coef="1" />
      <joint joint="b1_62r" coef="1" />
      <joint joint="N20_r" coef="-1" />
      <joint joint="b1_59" coef="-1" />
      <joint joint="b1_60" coef="-1" />
    </fixed>
    <fixed name="b1_65" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N26_r" coef="1" />
      <joint joint="b1_66r" coef="1" />
      <joint joint="N23_r" coef="-1" />
      <joint joint="b1_63" coef="-1" />
      <joint joint="b1_64" coef="-1" />
    </fixed>
    <fixed name="b1_69" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N29_r" coef="1" />
      <joint joint="b1_70r" coef="1" />
      <joint joint="N26_r" coef="-1" />
      <joint joint="b1_67" coef="-1" />
      <joint joint="b1_68" coef="-1" />
    </fixed>
    <fixed name="b1_72" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N21_r" coef="1" />
      <joint joint="b1_73r" coef="1" />
      <joint joint="N18_r" coef="-1" />
      <joint joint="b1_71" coef="-1" />
    </fixed>
    <fixed name="b1_76" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N24_r" coef="1" />
      <joint joint="b1_77r" coef="1" />
      <joint joint="N21_r" coef="-1" />
      <joint joint="b1_74" coef="-1" />
      <joint joint="b1_75" coef="-1" />
    </fixed>
    <fixed name="b1_80" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N27_r" coef="1" />
      <joint joint="b1_81r" coef="1" />
      <joint joint="N24_r" coef="-1" />
      <joint joint="b1_78" coef="-1" />
      <joint joint="b1_79" coef="-1" />
    </fixed>
    <fixed name="b1_84" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N30_r" coef="1" />
      <joint joint="b1_85r" coef="1" />
      <joint joint="N27_r" coef="-1" />
      <joint joint="b1_82" coef="-1" />
      <joint joint="b1_83" coef="-1" />
    </fixed>
    <fixed name="b1_88" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N33_r" coef="1" />
      <joint joint="b1_89r" coef="1" />
      <joint joint="N30_r" coef="-1" />
      <joint joint="b1_86" coef="-1" />
      <joint joint="b1_87" coef="-1" />
    </fixed>
    <fixed name="b1_92" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N36_r" coef="1" />
      <joint joint="b1_93r" coef="1" />
      <joint joint="N33_r" coef="-1" />
      <joint joint="b1_90" coef="-1" />
      <joint joint="b1_91" coef="-1" />
    </fixed>
    <fixed name="b1_95" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N28_r" coef="1" />
      <joint joint="b1_96r" coef="1" />
      <joint joint="N25_r" coef="-1" />
      <joint joint="b1_94" coef="-1" />
    </fixed>
    <fixed name="b1_99" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N31_r" coef="1" />
      <joint joint="b1_100r" coef="1" />
      <joint joint="N28_r" coef="-1" />
      <joint joint="b1_97" coef="-1" />
      <joint joint="b1_98" coef="-1" />
    </fixed>
    <fixed name="b1_103" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N34_r" coef="1" />
      <joint joint="b1_104r" coef="1" />
      <joint joint="N31_r" coef="-1" />
      <joint joint="b1_101" coef="-1" />
      <joint joint="b1_102" coef="-1" />
    </fixed>
    <fixed name="b1_107" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N37_r" coef="1" />
      <joint joint="b1_108r" coef="1" />
      <joint joint="N34_r" coef="-1" />
      <joint joint="b1_105" coef="-1" />
      <joint joint="b1_106" coef="-1" />
    </fixed>
    <fixed name="b1_111" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N40_r" coef="1" />
      <joint joint="b1_112r" coef="1" />
      <joint joint="N37_r" coef="-1" />
      <joint joint="b1_109" coef="-1" />
      <joint joint="b1_110" coef="-1" />
    </fixed>
    <fixed name="b1_115" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N43_r" coef="1" />
      <joint joint="b1_116r" coef="1" />
      <joint joint="N40_r" coef="-1" />
      <joint joint="b1_113" coef="-1" />
      <joint joint="b1_114" coef="-1" />
    </fixed>
    <fixed name="b1_118" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N35_r" coef="1" />
      <joint joint="b1_119r" coef="1" />
      <joint joint="N32_r" coef="-1" />
      <joint joint="b1_117" coef="-1" />
    </fixed>
    <fixed name="b1_122" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N38_r" coef="1" />
      <joint joint="b1_123r" coef="1" />
      <joint joint="N35_r" coef="-1" />
      <joint joint="b1_120" coef="-1" />
      <joint joint="b1_121" coef="-1" />
    </fixed>
    <fixed name="b1_126" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N41_r" coef="1" />
      <joint joint="b1_127r" coef="1" />
      <joint joint="N38_r" coef="-1" />
      <joint joint="b1_124" coef="-1" />
      <joint joint="b1_125" coef="-1" />
    </fixed>
    <fixed name="b1_130" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N44_r" coef="1" />
      <joint joint="b1_131r" coef="1" />
      <joint joint="N41_r" coef="-1" />
      <joint joint="b1_128" coef="-1" />
      <joint joint="b1_129" coef="-1" />
    </fixed>
    <fixed name="b1_134" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N47_r" coef="1" />
      <joint joint="b1_135r" coef="1" />
      <joint joint="N44_r" coef="-1" />
      <joint joint="b1_132" coef="-1" />
      <joint joint="b1_133" coef="-1" />
    </fixed>
    <fixed name="b1_138" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N50_r" coef="1" />
      <joint joint="b1_139r" coef="1" />
      <joint joint="N47_r" coef="-1" />
      <joint joint="b1_136" coef="-1" />
      <joint joint="b1_137" coef="-1" />
    </fixed>
    <fixed name="b1_141" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N42_r" coef="1" />
      <joint joint="b1_142r" coef="1" />
      <joint joint="N39_r" coef="-1" />
      <joint joint="b1_140" coef="-1" />
    </fixed>
    <fixed name="b1_145" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N45_r" coef="1" />
      <joint joint="b1_146r" coef="1" />
      <joint joint="N42_r" coef="-1" />
      <joint joint="b1_143" coef="-1" />
      <joint joint="b1_144" coef="-1" />
    </fixed>
    <fixed name="b1_149" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N48_r" coef="1" />
      <joint joint="b1_150r" coef="1" />
      <joint joint="N45_r" coef="-1" />
      <joint joint="b1_147" coef="-1" />
      <joint joint="b1_148" coef="-1" />
    </fixed>
    <fixed name="b1_153" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N51_r" coef="1" />
      <joint joint="b1_154r" coef="1" />
      <joint joint="N48_r" coef="-1" />
      <joint joint="b1_151" coef="-1" />
      <joint joint="b1_152" coef="-1" />
    </fixed>
    <fixed name="b1_157" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N54_r" coef="1" />
      <joint joint="b1_158r" coef="1" />
      <joint joint="N51_r" coef="-1" />
      <joint joint="b1_155" coef="-1" />
      <joint joint="b1_156" coef="-1" />
    </fixed>
    <fixed name="b1_161" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N57_r" coef="1" />
      <joint joint="b1_162r" coef="1" />
      <joint joint="N54_r" coef="-1" />
      <joint joint="b1_159" coef="-1" />
      <joint joint="b1_160" coef="-1" />
    </fixed>
    <fixed name="b1_164" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N49_r" coef="1" />
      <joint joint="b1_165r" coef="1" />
      <joint joint="N46_r" coef="-1" />
      <joint joint="b1_163" coef="-1" />
    </fixed>
    <fixed name="b1_168" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N52_r" coef="1" />
      <joint joint="b1_169r" coef="1" />
      <joint joint="N49_r" coef="-1" />
      <joint joint="b1_166" coef="-1" />
      <joint joint="b1_167" coef="-1" />
    </fixed>
    <fixed name="b1_172" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N55_r" coef="1" />
      <joint joint="b1_173r" coef="1" />
      <joint joint="N52_r" coef="-1" />
      <joint joint="b1_170" coef="-1" />
      <joint joint="b1_171" coef="-1" />
    </fixed>
    <fixed name="b1_176" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N58_r" coef="1" />
      <joint joint="b1_177r" coef="1" />
      <joint joint="N55_r" coef="-1" />
      <joint joint="b1_174" coef="-1" />
      <joint joint="b1_175" coef="-1" />
    </fixed>
    <fixed name="b1_180" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N61_r" coef="1" />
      <joint joint="b1_181r" coef="1" />
      <joint joint="N58_r" coef="-1" />
      <joint joint="b1_178" coef="-1" />
      <joint joint="b1_179" coef="-1" />
    </fixed>
    <fixed name="b1_184" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N64_r" coef="1" />
      <joint joint="b1_185r" coef="1" />
      <joint joint="N61_r" coef="-1" />
      <joint joint="b1_182" coef="-1" />
      <joint joint="b1_183" coef="-1" />
    </fixed>
    <fixed name="b1_187" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N56_r" coef="1" />
      <joint joint="b1_188r" coef="1" />
      <joint joint="N53_r" coef="-1" />
      <joint joint="b1_186" coef="-1" />
    </fixed>
    <fixed name="b1_191" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N59_r" coef="1" />
      <joint joint="b1_192r" coef="1" />
      <joint joint="N56_r" coef="-1" />
      <joint joint="b1_189" coef="-1" />
      <joint joint="b1_190" coef="-1" />
    </fixed>
    <fixed name="b1_195" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N62_r" coef="1" />
      <joint joint="b1_196r" coef="1" />
      <joint joint="N59_r" coef="-1" />
      <joint joint="b1_193" coef="-1" />
      <joint joint="b1_194" coef="-1" />
    </fixed>
    <fixed name="b1_199" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N65_r" coef="1" />
      <joint joint="b1_200r" coef="1" />
      <joint joint="N62_r" coef="-1" />
      <joint joint="b1_197" coef="-1" />
      <joint joint="b1_198" coef="-1" />
    </fixed>
    <fixed name="b1_203" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N68_r" coef="1" />
      <joint joint="b1_204r" coef="1" />
      <joint joint="N65_r" coef="-1" />
      <joint joint="b1_201" coef="-1" />
      <joint joint="b1_202" coef="-1" />
    </fixed>
    <fixed name="b1_207" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="b1_209" coef="1" />
      <joint joint="b1_208r" coef="1" />
      <joint joint="N68_r" coef="-1" />
      <joint joint="b1_205" coef="-1" />
      <joint joint="b1_206" coef="-1" />
    </fixed>
    <fixed name="b1_211" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N63_r" coef="1" />
      <joint joint="b1_212r" coef="1" />
      <joint joint="N60_r" coef="-1" />
      <joint joint="b1_210" coef="-1" />
    </fixed>
    <fixed name="b1_215" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N66_r" coef="1" />
      <joint joint="b1_216r" coef="1" />
      <joint joint="N63_r" coef="-1" />
      <joint joint="b1_213" coef="-1" />
      <joint joint="b1_214" coef="-1" />
    </fixed>
    <fixed name="b1_219" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N69_r" coef="1" />
      <joint joint="b1_220r" coef="1" />
      <joint joint="N66_r" coef="-1" />
      <joint joint="b1_217" coef="-1" />
      <joint joint="b1_218" coef="-1" />
    </fixed>
    <fixed name="b1_223" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="b1_225" coef="1" />
      <joint joint="b1_224r" coef="1" />
      <joint joint="N69_r" coef="-1" />
      <joint joint="b1_221" coef="-1" />
      <joint joint="b1_222" coef="-1" />
    </fixed>
    <fixed name="b1_227" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N70_r" coef="1" />
      <joint joint="b1_228r" coef="1" />
      <joint joint="N67_r" coef="-1" />
      <joint joint="b1_226" coef="-1" />
    </fixed>
    <fixed name="b1_231" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="b1_233" coef="1" />
      <joint joint="b1_232r" coef="1" />
      <joint joint="N70_r" coef="-1" />
      <joint joint="b1_229" coef="-1" />
      <joint joint="b1_230" coef="-1" />
    </fixed>
    <fixed name="b1_235" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N5_r" coef="1" />
      <joint joint="s2_1r" coef="1" />
      <joint joint="b1_236r" coef="1" />
      <joint joint="b1_257" coef="-1" />
      <joint joint="b1_234" coef="-1" />
    </fixed>
    <fixed name="b1_237" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_2" coef="1" />
      <joint joint="s2_1r" coef="-1" />
    </fixed>
    <fixed name="b1_239" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N9_r" coef="1" />
      <joint joint="s2_14r" coef="1" />
      <joint joint="b1_240r" coef="1" />
      <joint joint="N5_r" coef="-1" />
      <joint joint="s2_2" coef="-1" />
      <joint joint="b1_238" coef="-1" />
    </fixed>
    <fixed name="b1_241" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_15" coef="1" />
      <joint joint="s2_14r" coef="-1" />
    </fixed>
    <fixed name="b1_243" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N13_r" coef="1" />
      <joint joint="s2_27r" coef="1" />
      <joint joint="b1_244r" coef="1" />
      <joint joint="N9_r" coef="-1" />
      <joint joint="s2_15" coef="-1" />
      <joint joint="b1_242" coef="-1" />
    </fixed>
    <fixed name="b1_245" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_28" coef="1" />
      <joint joint="s2_27r" coef="-1" />
    </fixed>
    <fixed name="b1_247" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N17_r" coef="1" />
      <joint joint="s2_40r" coef="1" />
      <joint joint="b1_248r" coef="1" />
      <joint joint="N13_r" coef="-1" />
      <joint joint="s2_28" coef="-1" />
      <joint joint="b1_246" coef="-1" />
    </fixed>
    <fixed name="b1_249" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_41" coef="1" />
      <joint joint="s2_40r" coef="-1" />
    </fixed>
    <fixed name="b1_251" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N21_r" coef="1" />
      <joint joint="s2_53r" coef="1" />
      <joint joint="b1_252r" coef="1" />
      <joint joint="N17_r" coef="-1" />
      <joint joint="s2_41" coef="-1" />
      <joint joint="b1_250" coef="-1" />
    </fixed>
    <fixed name="b1_253" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_54" coef="1" />
      <joint joint="s2_53r" coef="-1" />
    </fixed>
    <fixed name="b1_255" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N25_r" coef="1" />
      <joint joint="s2_65" coef="1" />
      <joint joint="b1_256r" coef="1" />
      <joint joint="N21_r" coef="-1" />
      <joint joint="s2_54" coef="-1" />
      <joint joint="b1_254" coef="-1" />
    </fixed>
    <fixed name="b1_259" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N6_r" coef="1" />
      <joint joint="s2_5r" coef="1" />
      <joint joint="b1_260r" coef="1" />
      <joint joint="b1_273" coef="-1" />
      <joint joint="b1_258" coef="-1" />
    </fixed>
    <fixed name="b1_261" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_6" coef="1" />
      <joint joint="s2_5r" coef="-1" />
    </fixed>
    <fixed name="b1_263" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N10_r" coef="1" />
      <joint joint="s2_18r" coef="1" />
      <joint joint="b1_264r" coef="1" />
      <joint joint="N6_r" coef="-1" />
      <joint joint="s2_6" coef="-1" />
      <joint joint="b1_262" coef="-1" />
    </fixed>
    <fixed name="b1_265" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_19" coef="1" />
      <joint joint="s2_18r" coef="-1" />
    </fixed>
    <fixed name="b1_267" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N14_r" coef="1" />
      <joint joint="s2_31r" coef="1" />
      <joint joint="b1_268r" coef="1" />
      <joint joint="N10_r" coef="-1" />
      <joint joint="s2_19" coef="-1" />
      <joint joint="b1_266" coef="-1" />
    </fixed>
    <fixed name="b1_269" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_32" coef="1" />
      <joint joint="s2_31r" coef="-1" />
    </fixed>
    <fixed name="b1_271" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N18_r" coef="1" />
      <joint joint="s2_43" coef="1" />
      <joint joint="b1_272r" coef="1" />
      <joint joint="N14_r" coef="-1" />
      <joint joint="s2_32" coef="-1" />
      <joint joint="b1_270" coef="-1" />
    </fixed>
    <fixed name="b1_275" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N7_r" coef="1" />
      <joint joint="s2_9r" coef="1" />
      <joint joint="b1_276r" coef="1" />
      <joint joint="b1_281" coef="-1" />
      <joint joint="b1_274" coef="-1" />
    </fixed>
    <fixed name="b1_277" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_10" coef="1" />
      <joint joint="s2_9r" coef="-1" />
    </fixed>
    <fixed name="b1_279" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N11_r" coef="1" />
      <joint joint="s2_21" coef="1" />
      <joint joint="b1_280r" coef="1" />
      <joint joint="N7_r" coef="-1" />
      <joint joint="s2_10" coef="-1" />
      <joint joint="b1_278" coef="-1" />
    </fixed>
    <fixed name="b1_283" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N12_r" coef="1" />
      <joint joint="s2_23r" coef="1" />
      <joint joint="b1_284r" coef="1" />
      <joint joint="N8_r" coef="-1" />
      <joint joint="s2_12" coef="-1" />
      <joint joint="b1_282" coef="-1" />
    </fixed>
    <fixed name="b1_285" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_24" coef="1" />
      <joint joint="s2_23r" coef="-1" />
    </fixed>
    <fixed name="b1_287" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N16_r" coef="1" />
      <joint joint="s2_36r" coef="1" />
      <joint joint="b1_288r" coef="1" />
      <joint joint="N12_r" coef="-1" />
      <joint joint="s2_24" coef="-1" />
      <joint joint="b1_286" coef="-1" />
    </fixed>
    <fixed name="b1_289" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_37" coef="1" />
      <joint joint="s2_36r" coef="-1" />
    </fixed>
    <fixed name="b1_291" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N20_r" coef="1" />
      <joint joint="s2_49r" coef="1" />
      <joint joint="b1_292r" coef="1" />
      <joint joint="N16_r" coef="-1" />
      <joint joint="s2_37" coef="-1" />
      <joint joint="b1_290" coef="-1" />
    </fixed>
    <fixed name="b1_293" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_50" coef="1" />
      <joint joint="s2_49r" coef="-1" />
    </fixed>
    <fixed name="b1_295" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N24_r" coef="1" />
      <joint joint="s2_62r" coef="1" />
      <joint joint="b1_296r" coef="1" />
      <joint joint="N20_r" coef="-1" />
      <joint joint="s2_50" coef="-1" />
      <joint joint="b1_294" coef="-1" />
    </fixed>
    <fixed name="b1_297" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_63" coef="1" />
      <joint joint="s2_62r" coef="-1" />
    </fixed>
    <fixed name="b1_299" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N28_r" coef="1" />
      <joint joint="s2_75r" coef="1" />
      <joint joint="b1_300r" coef="1" />
      <joint joint="N24_r" coef="-1" />
      <joint joint="s2_63" coef="-1" />
      <joint joint="b1_298" coef="-1" />
    </fixed>
    <fixed name="b1_301" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_76" coef="1" />
      <joint joint="s2_75r" coef="-1" />
    </fixed>
    <fixed name="b1_303" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N32_r" coef="1" />
      <joint joint="s2_87" coef="1" />
      <joint joint="b1_304r" coef="1" />
      <joint joint="N28_r" coef="-1" />
      <joint joint="s2_76" coef="-1" />
      <joint joint="b1_302" coef="-1" />
    </fixed>
    <fixed name="b1_306" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N19_r" coef="1" />
      <joint joint="s2_45r" coef="1" />
      <joint joint="b1_307r" coef="1" />
      <joint joint="N15_r" coef="-1" />
      <joint joint="s2_34" coef="-1" />
      <joint joint="b1_305" coef="-1" />
    </fixed>
    <fixed name="b1_308" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_46" coef="1" />
      <joint joint="s2_45r" coef="-1" />
    </fixed>
    <fixed name="b1_310" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N23_r" coef="1" />
      <joint joint="s2_58r" coef="1" />
      <joint joint="b1_311r" coef="1" />
      <joint joint="N19_r" coef="-1" />
      <joint joint="s2_46" coef="-1" />
      <joint joint="b1_309" coef="-1" />
    </fixed>
    <fixed name="b1_312" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_59" coef="1" />
      <joint joint="s2_58r" coef="-1" />
    </fixed>
    <fixed name="b1_314" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N27_r" coef="1" />
      <joint joint="s2_71r" coef="1" />
      <joint joint="b1_315r" coef="1" />
      <joint joint="N23_r" coef="-1" />
      <joint joint="s2_59" coef="-1" />
      <joint joint="b1_313" coef="-1" />
    </fixed>
    <fixed name="b1_316" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_72" coef="1" />
      <joint joint="s2_71r" coef="-1" />
    </fixed>
    <fixed name="b1_318" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N31_r" coef="1" />
      <joint joint="s2_84r" coef="1" />
      <joint joint="b1_319r" coef="1" />
      <joint joint="N27_r" coef="-1" />
      <joint joint="s2_72" coef="-1" />
      <joint joint="b1_317" coef="-1" />
    </fixed>
    <fixed name="b1_320" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_85" coef="1" />
      <joint joint="s2_84r" coef="-1" />
    </fixed>
    <fixed name="b1_322" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N35_r" coef="1" />
      <joint joint="s2_97r" coef="1" />
      <joint joint="b1_323r" coef="1" />
      <joint joint="N31_r" coef="-1" />
      <joint joint="s2_85" coef="-1" />
      <joint joint="b1_321" coef="-1" />
    </fixed>
    <fixed name="b1_324" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_98" coef="1" />
      <joint joint="s2_97r" coef="-1" />
    </fixed>
    <fixed name="b1_326" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N39_r" coef="1" />
      <joint joint="s2_109" coef="1" />
      <joint joint="b1_327r" coef="1" />
      <joint joint="N35_r" coef="-1" />
      <joint joint="s2_98" coef="-1" />
      <joint joint="b1_325" coef="-1" />
    </fixed>
    <fixed name="b1_329" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N26_r" coef="1" />
      <joint joint="s2_67r" coef="1" />
      <joint joint="b1_330r" coef="1" />
      <joint joint="N22_r" coef="-1" />
      <joint joint="s2_56" coef="-1" />
      <joint joint="b1_328" coef="-1" />
    </fixed>
    <fixed name="b1_331" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_68" coef="1" />
      <joint joint="s2_67r" coef="-1" />
    </fixed>
    <fixed name="b1_333" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N30_r" coef="1" />
      <joint joint="s2_80r" coef="1" />
      <joint joint="b1_334r" coef="1" />
      <joint joint="N26_r" coef="-1" />
      <joint joint="s2_68" coef="-1" />
      <joint joint="b1_332" coef="-1" />
    </fixed>
    <fixed name="b1_335" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_81" coef="1" />
      <joint joint="s2_80r" coef="-1" />
    </fixed>
    <fixed name="b1_337" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N34_r" coef="1" />
      <joint joint="s2_93r" coef="1" />
      <joint joint="b1_338r" coef="1" />
      <joint joint="N30_r" coef="-1" />
      <joint joint="s2_81" coef="-1" />
      <joint joint="b1_336" coef="-1" />
    </fixed>
    <fixed name="b1_339" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_94" coef="1" />
      <joint joint="s2_93r" coef="-1" />
    </fixed>
    <fixed name="b1_341" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N38_r" coef="1" />
      <joint joint="s2_106r" coef="1" />
      <joint joint="b1_342r" coef="1" />
      <joint joint="N34_r" coef="-1" />
      <joint joint="s2_94" coef="-1" />
      <joint joint="b1_340" coef="-1" />
    </fixed>
    <fixed name="b1_343" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_107" coef="1" />
      <joint joint="s2_106r" coef="-1" />
    </fixed>
    <fixed name="b1_345" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N42_r" coef="1" />
      <joint joint="s2_119r" coef="1" />
      <joint joint="b1_346r" coef="1" />
      <joint joint="N38_r" coef="-1" />
      <joint joint="s2_107" coef="-1" />
      <joint joint="b1_344" coef="-1" />
    </fixed>
    <fixed name="b1_347" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_120" coef="1" />
      <joint joint="s2_119r" coef="-1" />
    </fixed>
    <fixed name="b1_349" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N46_r" coef="1" />
      <joint joint="s2_131" coef="1" />
      <joint joint="b1_350r" coef="1" />
      <joint joint="N42_r" coef="-1" />
      <joint joint="s2_120" coef="-1" />
      <joint joint="b1_348" coef="-1" />
    </fixed>
    <fixed name="b1_352" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N33_r" coef="1" />
      <joint joint="s2_89r" coef="1" />
      <joint joint="b1_353r" coef="1" />
      <joint joint="N29_r" coef="-1" />
      <joint joint="s2_78" coef="-1" />
      <joint joint="b1_351" coef="-1" />
    </fixed>
    <fixed name="b1_354" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_90" coef="1" />
      <joint joint="s2_89r" coef="-1" />
    </fixed>
    <fixed name="b1_356" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N37_r" coef="1" />
      <joint joint="s2_102r" coef="1" />
      <joint joint="b1_357r" coef="1" />
      <joint joint="N33_r" coef="-1" />
      <joint joint="s2_90" coef="-1" />
      <joint joint="b1_355" coef="-1" />
    </fixed>
    <fixed name="b1_358" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_103" coef="1" />
      <joint joint="s2_102r" coef="-1" />
    </fixed>
    <fixed name="b1_360" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N41_r" coef="1" />
      <joint joint="s2_115r" coef="1" />
      <joint joint="b1_361r" coef="1" />
      <joint joint="N37_r" coef="-1" />
      <joint joint="s2_103" coef="-1" />
      <joint joint="b1_359" coef="-1" />
    </fixed>
    <fixed name="b1_362" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_116" coef="1" />
      <joint joint="s2_115r" coef="-1" />
    </fixed>
    <fixed name="b1_364" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N45_r" coef="1" />
      <joint joint="s2_128r" coef="1" />
      <joint joint="b1_365r" coef="1" />
      <joint joint="N41_r" coef="-1" />
      <joint joint="s2_116" coef="-1" />
      <joint joint="b1_363" coef="-1" />
    </fixed>
    <fixed name="b1_366" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_129" coef="1" />
      <joint joint="s2_128r" coef="-1" />
    </fixed>
    <fixed name="b1_368" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N49_r" coef="1" />
      <joint joint="s2_141r" coef="1" />
      <joint joint="b1_369r" coef="1" />
      <joint joint="N45_r" coef="-1" />
      <joint joint="s2_129" coef="-1" />
      <joint joint="b1_367" coef="-1" />
    </fixed>
    <fixed name="b1_370" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_142" coef="1" />
      <joint joint="s2_141r" coef="-1" />
    </fixed>
    <fixed name="b1_372" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N53_r" coef="1" />
      <joint joint="s2_153" coef="1" />
      <joint joint="b1_373r" coef="1" />
      <joint joint="N49_r" coef="-1" />
      <joint joint="s2_142" coef="-1" />
      <joint joint="b1_371" coef="-1" />
    </fixed>
    <fixed name="b1_375" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N40_r" coef="1" />
      <joint joint="s2_111r" coef="1" />
      <joint joint="b1_376r" coef="1" />
      <joint joint="N36_r" coef="-1" />
      <joint joint="s2_100" coef="-1" />
      <joint joint="b1_374" coef="-1" />
    </fixed>
    <fixed name="b1_377" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_112" coef="1" />
      <joint joint="s2_111r" coef="-1" />
    </fixed>
    <fixed name="b1_379" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N44_r" coef="1" />
      <joint joint="s2_124r" coef="1" />
      <joint joint="b1_380r" coef="1" />
      <joint joint="N40_r" coef="-1" />
      <joint joint="s2_112" coef="-1" />
      <joint joint="b1_378" coef="-1" />
    </fixed>
    <fixed name="b1_381" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_125" coef="1" />
      <joint joint="s2_124r" coef="-1" />
    </fixed>
    <fixed name="b1_383" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N48_r" coef="1" />
      <joint joint="s2_137r" coef="1" />
      <joint joint="b1_384r" coef="1" />
      <joint joint="N44_r" coef="-1" />
      <joint joint="s2_125" coef="-1" />
      <joint joint="b1_382" coef="-1" />
    </fixed>
    <fixed name="b1_385" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_138" coef="1" />
      <joint joint="s2_137r" coef="-1" />
    </fixed>
    <fixed name="b1_387" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N52_r" coef="1" />
      <joint joint="s2_150r" coef="1" />
      <joint joint="b1_388r" coef="1" />
      <joint joint="N48_r" coef="-1" />
      <joint joint="s2_138" coef="-1" />
      <joint joint="b1_386" coef="-1" />
    </fixed>
    <fixed name="b1_389" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_151" coef="1" />
      <joint joint="s2_150r" coef="-1" />
    </fixed>
    <fixed name="b1_391" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N56_r" coef="1" />
      <joint joint="s2_163r" coef="1" />
      <joint joint="b1_392r" coef="1" />
      <joint joint="N52_r" coef="-1" />
      <joint joint="s2_151" coef="-1" />
      <joint joint="b1_390" coef="-1" />
    </fixed>
    <fixed name="b1_393" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_164" coef="1" />
      <joint joint="s2_163r" coef="-1" />
    </fixed>
    <fixed name="b1_395" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N60_r" coef="1" />
      <joint joint="s2_175" coef="1" />
      <joint joint="b1_396r" coef="1" />
      <joint joint="N56_r" coef="-1" />
      <joint joint="s2_164" coef="-1" />
      <joint joint="b1_394" coef="-1" />
    </fixed>
    <fixed name="b1_398" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N47_r" coef="1" />
      <joint joint="s2_133r" coef="1" />
      <joint joint="b1_399r" coef="1" />
      <joint joint="N43_r" coef="-1" />
      <joint joint="s2_122" coef="-1" />
      <joint joint="b1_397" coef="-1" />
    </fixed>
    <fixed name="b1_400" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_134" coef="1" />
      <joint joint="s2_133r" coef="-1" />
    </fixed>
    <fixed name="b1_402" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N51_r" coef="1" />
      <joint joint="s2_146r" coef="1" />
      <joint joint="b1_403r" coef="1" />
      <joint joint="N47_r" coef="-1" />
      <joint joint="s2_134" coef="-1" />
      <joint joint="b1_401" coef="-1" />
    </fixed>
    <fixed name="b1_404" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_147" coef="1" />
      <joint joint="s2_146r" coef="-1" />
    </fixed>
    <fixed name="b1_406" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N55_r" coef="1" />
      <joint joint="s2_159r" coef="1" />
      <joint joint="b1_407r" coef="1" />
      <joint joint="N51_r" coef="-1" />
      <joint joint="s2_147" coef="-1" />
      <joint joint="b1_405" coef="-1" />
    </fixed>
    <fixed name="b1_408" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_160" coef="1" />
      <joint joint="s2_159r" coef="-1" />
    </fixed>
    <fixed name="b1_410" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N59_r" coef="1" />
      <joint joint="s2_172r" coef="1" />
      <joint joint="b1_411r" coef="1" />
      <joint joint="N55_r" coef="-1" />
      <joint joint="s2_160" coef="-1" />
      <joint joint="b1_409" coef="-1" />
    </fixed>
    <fixed name="b1_412" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_173" coef="1" />
      <joint joint="s2_172r" coef="-1" />
    </fixed>
    <fixed name="b1_414" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N63_r" coef="1" />
      <joint joint="s2_185r" coef="1" />
      <joint joint="b1_415r" coef="1" />
      <joint joint="N59_r" coef="-1" />
      <joint joint="s2_173" coef="-1" />
      <joint joint="b1_413" coef="-1" />
    </fixed>
    <fixed name="b1_416" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_186" coef="1" />
      <joint joint="s2_185r" coef="-1" />
    </fixed>
    <fixed name="b1_418" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N67_r" coef="1" />
      <joint joint="s2_197" coef="1" />
      <joint joint="b1_419r" coef="1" />
      <joint joint="N63_r" coef="-1" />
      <joint joint="s2_186" coef="-1" />
      <joint joint="b1_417" coef="-1" />
    </fixed>
    <fixed name="b1_421" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N54_r" coef="1" />
      <joint joint="s2_155r" coef="1" />
      <joint joint="b1_422r" coef="1" />
      <joint joint="N50_r" coef="-1" />
      <joint joint="s2_144" coef="-1" />
      <joint joint="b1_420" coef="-1" />
    </fixed>
    <fixed name="b1_423" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_156" coef="1" />
      <joint joint="s2_155r" coef="-1" />
    </fixed>
    <fixed name="b1_425" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N58_r" coef="1" />
      <joint joint="s2_168r" coef="1" />
      <joint joint="b1_426r" coef="1" />
      <joint joint="N54_r" coef="-1" />
      <joint joint="s2_156" coef="-1" />
      <joint joint="b1_424" coef="-1" />
    </fixed>
    <fixed name="b1_427" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_169" coef="1" />
      <joint joint="s2_168r" coef="-1" />
    </fixed>
    <fixed name="b1_429" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N62_r" coef="1" />
      <joint joint="s2_181r" coef="1" />
      <joint joint="b1_430r" coef="1" />
      <joint joint="N58_r" coef="-1" />
      <joint joint="s2_169" coef="-1" />
      <joint joint="b1_428" coef="-1" />
    </fixed>
    <fixed name="b1_431" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_182" coef="1" />
      <joint joint="s2_181r" coef="-1" />
    </fixed>
    <fixed name="b1_433" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N66_r" coef="1" />
      <joint joint="s2_194r" coef="1" />
      <joint joint="b1_434r" coef="1" />
      <joint joint="N62_r" coef="-1" />
      <joint joint="s2_182" coef="-1" />
      <joint joint="b1_432" coef="-1" />
    </fixed>
    <fixed name="b1_435" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_195" coef="1" />
      <joint joint="s2_194r" coef="-1" />
    </fixed>
    <fixed name="b1_437" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N70_r" coef="1" />
      <joint joint="s2_207r" coef="1" />
      <joint joint="b1_438r" coef="1" />
      <joint joint="N66_r" coef="-1" />
      <joint joint="s2_195" coef="-1" />
      <joint joint="b1_436" coef="-1" />
    </fixed>
    <fixed name="b1_439" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_208" coef="1" />
      <joint joint="s2_207r" coef="-1" />
    </fixed>
    <fixed name="b1_441" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="b1_443" coef="1" />
      <joint joint="b1_442r" coef="1" />
      <joint joint="N70_r" coef="-1" />
      <joint joint="s2_208" coef="-1" />
      <joint joint="b1_440" coef="-1" />
    </fixed>
    <fixed name="b1_445" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N61_r" coef="1" />
      <joint joint="s2_177r" coef="1" />
      <joint joint="b1_446r" coef="1" />
      <joint joint="N57_r" coef="-1" />
      <joint joint="s2_166" coef="-1" />
      <joint joint="b1_444" coef="-1" />
    </fixed>
    <fixed name="b1_447" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_178" coef="1" />
      <joint joint="s2_177r" coef="-1" />
    </fixed>
    <fixed name="b1_449" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N65_r" coef="1" />
      <joint joint="s2_190r" coef="1" />
      <joint joint="b1_450r" coef="1" />
      <joint joint="N61_r" coef="-1" />
      <joint joint="s2_178" coef="-1" />
      <joint joint="b1_448" coef="-1" />
    </fixed>
    <fixed name="b1_451" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_191" coef="1" />
      <joint joint="s2_190r" coef="-1" />
    </fixed>
    <fixed name="b1_453" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N69_r" coef="1" />
      <joint joint="s2_203r" coef="1" />
      <joint joint="b1_454r" coef="1" />
      <joint joint="N65_r" coef="-1" />
      <joint joint="s2_191" coef="-1" />
      <joint joint="b1_452" coef="-1" />
    </fixed>
    <fixed name="b1_455" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_204" coef="1" />
      <joint joint="s2_203r" coef="-1" />
    </fixed>
    <fixed name="b1_457" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="b1_459" coef="1" />
      <joint joint="b1_458r" coef="1" />
      <joint joint="N69_r" coef="-1" />
      <joint joint="s2_204" coef="-1" />
      <joint joint="b1_456" coef="-1" />
    </fixed>
    <fixed name="b1_461" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="N68_r" coef="1" />
      <joint joint="s2_199r" coef="1" />
      <joint joint="b1_462r" coef="1" />
      <joint joint="N64_r" coef="-1" />
      <joint joint="s2_188" coef="-1" />
      <joint joint="b1_460" coef="-1" />
    </fixed>
    <fixed name="b1_463" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="s2_200" coef="1" />
      <joint joint="s2_199r" coef="-1" />
    </fixed>
    <fixed name="b1_465" stiffness="2.0 0.0 -0.3333333333333333" springlength="0.0 0.0">
      <joint joint="b1_467" coef="1" />
      <joint joint="b1_466r" coef="1" />
      <joint joint="N68_r" coef="-1" />
      <joint joint="s2_200" coef="-1" />
      <joint joint="b1_464" coef="-1" />
    </fixed>
    <fixed name="s2_0" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_1r" coef="1" />
      <joint joint="b1_3" coef="-1" />
    </fixed>
    <fixed name="s2_3" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_3" coef="1" />
      <joint joint="s2_2" coef="-1" />
    </fixed>
    <fixed name="s2_4" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_5r" coef="1" />
      <joint joint="b1_11" coef="-1" />
    </fixed>
    <fixed name="s2_7" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_11" coef="1" />
      <joint joint="s2_6" coef="-1" />
    </fixed>
    <fixed name="s2_8" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_9r" coef="1" />
      <joint joint="b1_27" coef="-1" />
    </fixed>
    <fixed name="s2_11" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_27" coef="1" />
      <joint joint="s2_10" coef="-1" />
    </fixed>
    <fixed name="s2_13" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_14r" coef="1" />
      <joint joint="b1_15" coef="-1" />
    </fixed>
    <fixed name="s2_16" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_15" coef="1" />
      <joint joint="s2_15" coef="-1" />
    </fixed>
    <fixed name="s2_17" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_18r" coef="1" />
      <joint joint="b1_31" coef="-1" />
    </fixed>
    <fixed name="s2_20" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_31" coef="1" />
      <joint joint="s2_19" coef="-1" />
    </fixed>
    <fixed name="s2_22" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_23r" coef="1" />
      <joint joint="b1_19" coef="-1" />
    </fixed>
    <fixed name="s2_25" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_19" coef="1" />
      <joint joint="s2_24" coef="-1" />
    </fixed>
    <fixed name="s2_26" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_27r" coef="1" />
      <joint joint="b1_35" coef="-1" />
    </fixed>
    <fixed name="s2_29" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_35" coef="1" />
      <joint joint="s2_28" coef="-1" />
    </fixed>
    <fixed name="s2_30" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_31r" coef="1" />
      <joint joint="b1_51" coef="-1" />
    </fixed>
    <fixed name="s2_33" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_51" coef="1" />
      <joint joint="s2_32" coef="-1" />
    </fixed>
    <fixed name="s2_35" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_36r" coef="1" />
      <joint joint="b1_39" coef="-1" />
    </fixed>
    <fixed name="s2_38" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_39" coef="1" />
      <joint joint="s2_37" coef="-1" />
    </fixed>
    <fixed name="s2_39" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_40r" coef="1" />
      <joint joint="b1_55" coef="-1" />
    </fixed>
    <fixed name="s2_42" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_55" coef="1" />
      <joint joint="s2_41" coef="-1" />
    </fixed>
    <fixed name="s2_44" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_45r" coef="1" />
      <joint joint="b1_43" coef="-1" />
    </fixed>
    <fixed name="s2_47" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_43" coef="1" />
      <joint joint="s2_46" coef="-1" />
    </fixed>
    <fixed name="s2_48" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_49r" coef="1" />
      <joint joint="b1_59" coef="-1" />
    </fixed>
    <fixed name="s2_51" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_59" coef="1" />
      <joint joint="s2_50" coef="-1" />
    </fixed>
    <fixed name="s2_52" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_53r" coef="1" />
      <joint joint="b1_74" coef="-1" />
    </fixed>
    <fixed name="s2_55" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_74" coef="1" />
      <joint joint="s2_54" coef="-1" />
    </fixed>
    <fixed name="s2_57" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_58r" coef="1" />
      <joint joint="b1_63" coef="-1" />
    </fixed>
    <fixed name="s2_60" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_63" coef="1" />
      <joint joint="s2_59" coef="-1" />
    </fixed>
    <fixed name="s2_61" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_62r" coef="1" />
      <joint joint="b1_78" coef="-1" />
    </fixed>
    <fixed name="s2_64" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_78" coef="1" />
      <joint joint="s2_63" coef="-1" />
    </fixed>
    <fixed name="s2_66" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_67r" coef="1" />
      <joint joint="b1_67" coef="-1" />
    </fixed>
    <fixed name="s2_69" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_67" coef="1" />
      <joint joint="s2_68" coef="-1" />
    </fixed>
    <fixed name="s2_70" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_71r" coef="1" />
      <joint joint="b1_82" coef="-1" />
    </fixed>
    <fixed name="s2_73" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_82" coef="1" />
      <joint joint="s2_72" coef="-1" />
    </fixed>
    <fixed name="s2_74" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_75r" coef="1" />
      <joint joint="b1_97" coef="-1" />
    </fixed>
    <fixed name="s2_77" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_97" coef="1" />
      <joint joint="s2_76" coef="-1" />
    </fixed>
    <fixed name="s2_79" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_80r" coef="1" />
      <joint joint="b1_86" coef="-1" />
    </fixed>
    <fixed name="s2_82" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_86" coef="1" />
      <joint joint="s2_81" coef="-1" />
    </fixed>
    <fixed name="s2_83" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_84r" coef="1" />
      <joint joint="b1_101" coef="-1" />
    </fixed>
    <fixed name="s2_86" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_101" coef="1" />
      <joint joint="s2_85" coef="-1" />
    </fixed>
    <fixed name="s2_88" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_89r" coef="1" />
      <joint joint="b1_90" coef="-1" />
    </fixed>
    <fixed name="s2_91" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_90" coef="1" />
      <joint joint="s2_90" coef="-1" />
    </fixed>
    <fixed name="s2_92" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_93r" coef="1" />
      <joint joint="b1_105" coef="-1" />
    </fixed>
    <fixed name="s2_95" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_105" coef="1" />
      <joint joint="s2_94" coef="-1" />
    </fixed>
    <fixed name="s2_96" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_97r" coef="1" />
      <joint joint="b1_120" coef="-1" />
    </fixed>
    <fixed name="s2_99" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_120" coef="1" />
      <joint joint="s2_98" coef="-1" />
    </fixed>
    <fixed name="s2_101" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_102r" coef="1" />
      <joint joint="b1_109" coef="-1" />
    </fixed>
    <fixed name="s2_104" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_109" coef="1" />
      <joint joint="s2_103" coef="-1" />
    </fixed>
    <fixed name="s2_105" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_106r" coef="1" />
      <joint joint="b1_124" coef="-1" />
    </fixed>
    <fixed name="s2_108" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_124" coef="1" />
      <joint joint="s2_107" coef="-1" />
    </fixed>
    <fixed name="s2_110" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_111r" coef="1" />
      <joint joint="b1_113" coef="-1" />
    </fixed>
    <fixed name="s2_113" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_113" coef="1" />
      <joint joint="s2_112" coef="-1" />
    </fixed>
    <fixed name="s2_114" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_115r" coef="1" />
      <joint joint="b1_128" coef="-1" />
    </fixed>
    <fixed name="s2_117" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_128" coef="1" />
      <joint joint="s2_116" coef="-1" />
    </fixed>
    <fixed name="s2_118" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_119r" coef="1" />
      <joint joint="b1_143" coef="-1" />
    </fixed>
    <fixed name="s2_121" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_143" coef="1" />
      <joint joint="s2_120" coef="-1" />
    </fixed>
    <fixed name="s2_123" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_124r" coef="1" />
      <joint joint="b1_132" coef="-1" />
    </fixed>
    <fixed name="s2_126" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_132" coef="1" />
      <joint joint="s2_125" coef="-1" />
    </fixed>
    <fixed name="s2_127" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_128r" coef="1" />
      <joint joint="b1_147" coef="-1" />
    </fixed>
    <fixed name="s2_130" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_147" coef="1" />
      <joint joint="s2_129" coef="-1" />
    </fixed>
    <fixed name="s2_132" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_133r" coef="1" />
      <joint joint="b1_136" coef="-1" />
    </fixed>
    <fixed name="s2_135" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_136" coef="1" />
      <joint joint="s2_134" coef="-1" />
    </fixed>
    <fixed name="s2_136" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_137r" coef="1" />
      <joint joint="b1_151" coef="-1" />
    </fixed>
    <fixed name="s2_139" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_151" coef="1" />
      <joint joint="s2_138" coef="-1" />
    </fixed>
    <fixed name="s2_140" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_141r" coef="1" />
      <joint joint="b1_166" coef="-1" />
    </fixed>
    <fixed name="s2_143" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_166" coef="1" />
      <joint joint="s2_142" coef="-1" />
    </fixed>
    <fixed name="s2_145" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_146r" coef="1" />
      <joint joint="b1_155" coef="-1" />
    </fixed>
    <fixed name="s2_148" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_155" coef="1" />
      <joint joint="s2_147" coef="-1" />
    </fixed>
    <fixed name="s2_149" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_150r" coef="1" />
      <joint joint="b1_170" coef="-1" />
    </fixed>
    <fixed name="s2_152" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_170" coef="1" />
      <joint joint="s2_151" coef="-1" />
    </fixed>
    <fixed name="s2_154" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_155r" coef="1" />
      <joint joint="b1_159" coef="-1" />
    </fixed>
    <fixed name="s2_157" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_159" coef="1" />
      <joint joint="s2_156" coef="-1" />
    </fixed>
    <fixed name="s2_158" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_159r" coef="1" />
      <joint joint="b1_174" coef="-1" />
    </fixed>
    <fixed name="s2_161" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_174" coef="1" />
      <joint joint="s2_160" coef="-1" />
    </fixed>
    <fixed name="s2_162" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_163r" coef="1" />
      <joint joint="b1_189" coef="-1" />
    </fixed>
    <fixed name="s2_165" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_189" coef="1" />
      <joint joint="s2_164" coef="-1" />
    </fixed>
    <fixed name="s2_167" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_168r" coef="1" />
      <joint joint="b1_178" coef="-1" />
    </fixed>
    <fixed name="s2_170" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_178" coef="1" />
      <joint joint="s2_169" coef="-1" />
    </fixed>
    <fixed name="s2_171" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_172r" coef="1" />
      <joint joint="b1_193" coef="-1" />
    </fixed>
    <fixed name="s2_174" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_193" coef="1" />
      <joint joint="s2_173" coef="-1" />
    </fixed>
    <fixed name="s2_176" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_177r" coef="1" />
      <joint joint="b1_182" coef="-1" />
    </fixed>
    <fixed name="s2_179" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_182" coef="1" />
      <joint joint="s2_178" coef="-1" />
    </fixed>
    <fixed name="s2_180" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_181r" coef="1" />
      <joint joint="b1_197" coef="-1" />
    </fixed>
    <fixed name="s2_183" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_197" coef="1" />
      <joint joint="s2_182" coef="-1" />
    </fixed>
    <fixed name="s2_184" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_185r" coef="1" />
      <joint joint="b1_213" coef="-1" />
    </fixed>
    <fixed name="s2_187" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_213" coef="1" />
      <joint joint="s2_186" coef="-1" />
    </fixed>
    <fixed name="s2_189" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_190r" coef="1" />
      <joint joint="b1_201" coef="-1" />
    </fixed>
    <fixed name="s2_192" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_201" coef="1" />
      <joint joint="s2_191" coef="-1" />
    </fixed>
    <fixed name="s2_193" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_194r" coef="1" />
      <joint joint="b1_217" coef="-1" />
    </fixed>
    <fixed name="s2_196" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_217" coef="1" />
      <joint joint="s2_195" coef="-1" />
    </fixed>
    <fixed name="s2_198" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_199r" coef="1" />
      <joint joint="b1_205" coef="-1" />
    </fixed>
    <fixed name="s2_201" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_205" coef="1" />
      <joint joint="s2_200" coef="-1" />
    </fixed>
    <fixed name="s2_202" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_203r" coef="1" />
      <joint joint="b1_221" coef="-1" />
    </fixed>
    <fixed name="s2_205" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_221" coef="1" />
      <joint joint="s2_204" coef="-1" />
    </fixed>
    <fixed name="s2_206" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="s2_207r" coef="1" />
      <joint joint="b1_229" coef="-1" />
    </fixed>
    <fixed name="s2_209" stiffness="2.2 0.0 0.0" springlength="0.0 0.0">
      <joint joint="b1_229" coef="1" />
      <joint joint="s2_208" coef="-1" />
    </fixed>
  </tendon>
  <equality>
    <connect name="pin_P75_c1" body1="P75_c1" body2="P75" anchor="0 0 0" />
    <connect name="pin_P78_c1" body1="P78_c1" body2="P78" anchor="0 0 0" />
    <connect name="pin_P81_c1" body1="P81_c1" body2="P81" anchor="0 0 0" />
    <connect name="pin_P84_c1" body1="P84_c1" body2="P84" anchor="0 0 0" />
    <connect name="pin_P87_c1" body1="P87_c1" body2="P87" anchor="0 0 0" />
    <connect name="pin_P90_c1" body1="P90_c1" body2="P90" anchor="0 0 0" />
    <connect name="pin_P93_c1" body1="P93_c1" body2="P93" anchor="0 0 0" />
    <connect name="pin_P96_c1" body1="P96_c1" body2="P96" anchor="0 0 0" />
    <connect name="pin_P99_c1" body1="P99_c1" body2="P99" anchor="0 0 0" />
    <connect name="pin_P102_c1" body1="P102_c1" body2="P102" anchor="0 0 0" />
    <connect name="pin_P105_c1" body1="P105_c1" body2="P105" anchor="0 0 0" />
    <connect name="pin_P108_c1" body1="P108_c1" body2="P108" anchor="0 0 0" />
    <connect name="pin_P111_c1" body1="P111_c1" body2="P111" anchor="0 0 0" />
    <connect name="pin_P114_c1" body1="P114_c1" body2="P114" anchor="0 0 0" />
    <connect name="pin_P117_c1" body1="P117_c1" body2="P117" anchor="0 0 0" />
    <connect name="pin_P120_c1" body1="P120_c1" body2="P120" anchor="0 0 0" />
    <connect name="pin_P123_c1" body1="P123_c1" body2="P123" anchor="0 0 0" />
    <connect name="pin_P126_c1" body1="P126_c1" body2="P126" anchor="0 0 0" />
    <connect name="pin_P129_c1" body1="P129_c1" body2="P129" anchor="0 0 0" />
    <connect name="pin_P132_c1" body1="P132_c1" body2="P132" anchor="0 0 0" />
    <connect name="pin_P135_c1" body1="P135_c1" body2="P135" anchor="0 0 0" />
    <connect name="pin_P138_c1" body1="P138_c1" body2="P138" anchor="0 0 0" />
    <connect name="pin_P141_c1" body1="P141_c1" body2="P141" anchor="0 0 0" />
    <connect name="pin_P144_c1" body1="P144_c1" body2="P144" anchor="0 0 0" />
    <connect name="pin_P147_c1" body1="P147_c1" body2="P147" anchor="0 0 0" />
    <connect name="pin_P150_c1" body1="P150_c1" body2="P150" anchor="0 0 0" />
    <connect name="pin_P153_c1" body1="P153_c1" body2="P153" anchor="0 0 0" />
    <connect name="pin_P156_c1" body1="P156_c1" body2="P156" anchor="0 0 0" />
    <connect name="pin_P159_c1" body1="P159_c1" body2="P159" anchor="0 0 0" />
    <connect name="pin_P162_c1" body1="P162_c1" body2="P162" anchor="0 0 0" />
    <connect name="pin_P165_c1" body1="P165_c1" body2="P165" anchor="0 0 0" />
    <connect name="pin_P168_c1" body1="P168_c1" body2="P168" anchor="0 0 0" />
    <connect name="pin_P171_c1" body1="P171_c1" body2="P171" anchor="0 0 0" />
    <connect name="pin_P174_c1" body1="P174_c1" body2="P174" anchor="0 0 0" />
    <connect name="pin_P177_c1" body1="P177_c1" body2="P177" anchor="0 0 0" />
    <connect name="pin_P180_c1" body1="P180_c1" body2="P180" anchor="0 0 0" />
    <connect name="pin_P183_c1" body1="P183_c1" body2="P183" anchor="0 0 0" />
    <connect name="pin_P186_c1" body1="P186_c1" body2="P186" anchor="0 0 0" />
    <connect name="pin_P189_c1" body1="P189_c1" body2="P189" anchor="0 0 0" />
    <connect name="pin_P192_c1" body1="P192_c1" body2="P192" anchor="0 0 0" />
    <connect name="pin_P195_c1" body1="P195_c1" body2="P195" anchor="0 0 0" />
    <connect name="pin_P198_c1" body1="P198_c1" body2="P198" anchor="0 0 0" />
    <connect name="pin_P201_c1" body1="P201_c1" body2="P201" anchor="0 0 0" />
    <connect name="pin_P204_c1" body1="P204_c1" body2="P204" anchor="0 0 0" />
    <connect name="pin_P207_c1" body1="P207_c1" body2="P207" anchor="0 0 0" />
    <connect name="pin_P210_c1" body1="P210_c1" body2="P210" anchor="0 0 0" />
    <connect name="pin_P213_c1" body1="P213_c1" body2="P213" anchor="0 0 0" />
    <connect name="pin_P216_c1" body1="P216_c1" body2="P216" anchor="0 0 0" />
    <connect name="pin_P219_c1" body1="P219_c1" body2="P219" anchor="0 0 0" />
    <connect name="pin_P222_c1" body1="P222_c1" body2="P222" anchor="0 0 0" />
    <connect name="pin_P225_c1" body1="P225_c1" body2="P225" anchor="0 0 0" />
    <connect name="pin_P228_c1" body1="P228_c1" body2="P228" anchor="0 0 0" />
    <connect name="pin_P231_c1" body1="P231_c1" body2="P231" anchor="0 0 0" />
    <connect name="pin_P234_c1" body1="P234_c1" body2="P234" anchor="0 0 0" />
    <connect name="pin_P237_c1" body1="P237_c1" body2="P237" anchor="0 0 0" />
    <connect name="pin_P240_c1" body1="P240_c1" body2="P240" anchor="0 0 0" />
    <connect name="pin_P243_c1" body1="P243_c1" body2="P243" anchor="0 0 0" />
    <connect name="pin_P246_c1" body1="P246_c1" body2="P246" anchor="0 0 0" />
    <connect name="pin_P249_c1" body1="P249_c1" body2="P249" anchor="0 0 0" />
    <connect name="pin_P252_c1" body1="P252_c1" body2="P252" anchor="0 0 0" />
    <connect name="pin_P255_c1" body1="P255_c1" body2="P255" anchor="0 0 0" />
    <connect name="pin_P258_c1" body1="P258_c1" body2="P258" anchor="0 0 0" />
    <connect name="pin_P261_c1" body1="P261_c1" body2="P261" anchor="0 0 0" />
    <connect name="pin_P264_c1" body1="P264_c1" body2="P264" anchor="0 0 0" />
    <connect name="pin_P267_c1" body1="P267_c1" body2="P267" anchor="0 0 0" />
    <connect name="pin_P270_c1" body1="P270_c1" body2="P270" anchor="0 0 0" />
    <connect name="pin_P273_c1" body1="P273_c1" body2="P273" anchor="0 0 0" />
    <connect name="pin_P276_c1" body1="P276_c1" body2="P276" anchor="0 0 0" />
    <connect name="pin_P279_c1" body1="P279_c1" body2="P279" anchor="0 0 0" />
    <connect name="pin_P282_c1" body1="P282_c1" body2="P282" anchor="0 0 0" />
    <connect name="pin_P285_c1" body1="P285_c1" body2="P285" anchor="0 0 0" />
    <connect name="pin_P288_c1" body1="P288_c1" body2="P288" anchor="0 0 0" />
    <connect name="pin_P291_c1" body1="P291_c1" body2="P291" anchor="0 0 0" />
    <connect name="pin_P294_c1" body1="P294_c1" body2="P294" anchor="0 0 0" />
    <connect name="pin_P297_c1" body1="P297_c1" body2="P297" anchor="0 0 0" />
    <connect name="pin_P300_c1" body1="P300_c1" body2="P300" anchor="0 0 0" />
    <connect name="pin_P303_c1" body1="P303_c1" body2="P303" anchor="0 0 0" />
    <connect name="pin_P306_c1" body1="P306_c1" body2="P306" anchor="0 0 0" />
    <connect name="pin_P309_c1" body1="P309_c1" body2="P309" anchor="0 0 0" />
    <connect name="pin_P312_c1" body1="P312_c1" body2="P312" anchor="0 0 0" />
    <connect name="pin_P315_c1" body1="P315_c1" body2="P315" anchor="0 0 0" />
    <connect name="pin_P318_c1" body1="P318_c1" body2="P318" anchor="0 0 0" />
    <connect name="pin_P321_c1" body1="P321_c1" body2="P321" anchor="0 0 0" />
    <connect name="pin_P324_c1" body1="P324_c1" body2="P324" anchor="0 0 0" />
    <connect name="pin_P327_c1" body1="P327_c1" body2="P327" anchor="0 0 0" />
    <connect name="pin_P330_c1" body1="P330_c1" body2="P330" anchor="0 0 0" />
    <connect name="pin_P333_c1" body1="P333_c1" body2="P333" anchor="0 0 0" />
    <connect name="pin_P336_c1" body1="P336_c1" body2="P336" anchor="0 0 0" />
    <connect name="pin_P339_c1" body1="P339_c1" body2="P339" anchor="0 0 0" />
    <connect name="pin_P342_c1" body1="P342_c1" body2="P342" anchor="0 0 0" />
    <connect name="pin_P345_c1" body1="P345_c1" body2="P345" anchor="0 0 0" />
    <connect name="pin_P348_c1" body1="P348_c1" body2="P348" anchor="0 0 0" />
    <connect name="pin_P351_c1" body1="P351_c1" body2="P351" anchor="0 0 0" />
    <connect name="pin_P354_c1" body1="P354_c1" body2="P354" anchor="0 0 0" />
    <connect name="pin_P357_c1" body1="P357_c1" body2="P357" anchor="0 0 0" />
    <connect name="pin_P360_c1" body1="P360_c1" body2="P360" anchor="0 0 0" />
    <connect name="pin_P363_c1" body1="P363_c1" body2="P363" anchor="0 0 0" />
    <connect name="pin_P366_c1" body1="P366_c1" body2="P366" anchor="0 0 0" />
    <connect name="pin_P369_c1" body1="P369_c1" body2="P369" anchor="0 0 0" />
    <connect name="pin_P372_c1" body1="P372_c1" body2="P372" anchor="0 0 0" />
    <connect name="pin_P375_c1" body1="P375_c1" body2="P375" anchor="0 0 0" />
    <connect name="pin_P378_c1" body1="P378_c1" body2="P378" anchor="0 0 0" />
    <connect name="pin_P381_c1" body1="P381_c1" body2="P381" anchor="0 0 0" />
    <connect name="pin_P384_c1" body1="P384_c1" body2="P384" anchor="0 0 0" />
    <connect name="pin_P387_c1" body1="P387_c1" body2="P387" anchor="0 0 0" />
    <connect name="pin_P390_c1" body1="P390_c1" body2="P390" anchor="0 0 0" />
    <connect name="pin_P393_c1" body1="P393_c1" body2="P393" anchor="0 0 0" />
    <connect name="pin_P396_c1" body1="P396_c1" body2="P396" anchor="0 0 0" />
    <connect name="pin_P399_c1" body1="P399_c1" body2="P399" anchor="0 0 0" />
    <connect name="pin_P402_c1" body1="P402_c1" body2="P402" anchor="0 0 0" />
    <connect name="pin_P405_c1" body1="P405_c1" body2="P405" anchor="0 0 0" />
    <connect name="pin_P408_c1" body1="P408_c1" body2="P408" anchor="0 0 0" />
    <connect name="pin_P411_c1" body1="P411_c1" body2="P411" anchor="0 0 0" />
    <connect name="pin_P414_c1" body1="P414_c1" body2="P414" anchor="0 0 0" />
    <connect name="pin_P417_c1" body1="P417_c1" body2="P417" anchor="0 0 0" />
    <connect name="pin_P420_c1" body1="P420_c1" body2="P420" anchor="0 0 0" />
    <connect name="pin_P423_c1" body1="P423_c1" body2="P423" anchor="0 0 0" />
    <connect name="pin_P426_c1" body1="P426_c1" body2="P426" anchor="0 0 0" />
    <connect name="pin_P429_c1" body1="P429_c1" body2="P429" anchor="0 0 0" />
    <connect name="pin_P432_c1" body1="P432_c1" body2="P432" anchor="0 0 0" />
  </equality>
  <actuator>
    <general name="grip_drive" joint="grip_x" ctrlrange="-121 121" input="pos" biastype="affine" gainprm="6500" biasprm="0 -6500" />
  </actuator>
  <custom>
    <text name="panto_mj" data="{&quot;format&quot;:&quot;panto-mjcf/1&quot;,&quot;specimen&quot;:{&quot;nx&quot;:20,&quot;ny&quot;:3,&quot;pitch_mm&quot;:13.0,&quot;subdivisions&quot;:4},&quot;u_max_mm&quot;:12.0,&quot;layout&quot;:&quot;star&quot;,&quot;cosine&quot;:&quot;taylor4&quot;,&quot;stiffness&quot;:{&quot;a_N_per_mm&quot;:6.5,&quot;b_Nmm&quot;:2.0,&quot;s_Nmm&quot;:2.2},&quot;bending&quot;:&quot;cosine&quot;,&quot;families&quot;:[{&quot;index&quot;:0,&quot;cls&quot;:&quot;Axial&quot;,&quot;kind&quot;:&quot;a&quot;,&quot;n&quot;:480,&quot;law&quot;:&quot;Quadratic&quot;,&quot;law_params&quot;:{},&quot;structure&quot;:&quot;lattice:0&quot;},{&quot;index&quot;:1,&quot;cls&quot;:&quot;Angle&quot;,&quot;kind&quot;:&quot;b&quot;,&quot;n&quot;:468,&quot;law&quot;:&quot;Cosine&quot;,&quot;law_params&quot;:{},&quot;structure&quot;:&quot;lattice:1&quot;},{&quot;index&quot;:2,&quot;cls&quot;:&quot;Angle&quot;,&quot;kind&quot;:&quot;s&quot;,&quot;n&quot;:210,&quot;law&quot;:&quot;Quadratic&quot;,&quot;law_params&quot;:{},&quot;structure&quot;:&quot;lattice:2&quot;}],&quot;dynamics&quot;:{&quot;tau_s&quot;:3e-05,&quot;zeta&quot;:1.0},&quot;visual&quot;:{&quot;beam_mm&quot;:1.0,&quot;layer_gap_mm&quot;:2.0,&quot;pivot_diameter_mm&quot;:0.9,&quot;pivot_height_mm&quot;:2.0,&quot;density_t_per_mm3&quot;:1e-09},&quot;units&quot;:&quot;length mm, force N, time s, mass t, energy N*mm, angle rad&quot;}" />
  </custom>
</mujoco>
