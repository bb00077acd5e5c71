<mujoco model="scene">
  <include file="model.xml"/>
  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <global azimuth="90" elevation="-90"/>
  </visual>
  <worldbody>
    <light name="top" pos="390 0 858" dir="0 0 -1" directional="true"/>
    <camera name="front" pos="390 0 858" xyaxes="1 0 0 0 1 0" fovy="45"/>
  </worldbody>
</mujoco>
