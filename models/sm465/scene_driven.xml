<mujoco model="sm465_driven scene">
  <include file="sm465_driven.xml"/>

  <option integrator="implicitfast" timestep="0.001"/>

  <statistic center="0 0 0.3175" extent="0.4093"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="-50" elevation="-25"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072"/>
    <texture type="2d" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4"
      rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="5 5" reflectance="0"/>
  </asset>

  <worldbody>
    <light pos="0.2456 -0.4052 1.5454" dir="-0.2 0.33 -1" directional="true"/>
    <light pos="-0.6139 0.6139 1.177" dir="0.5 -0.5 -0.7" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" pos="0 0 0" size="0 0 0.05" type="plane" material="groundplane"/>
    <camera name="overview" pos="0.62 -0.8 0.5625" xyaxes="0.7809 0.6247 0 -0.1537 0.1921 0.9693" fovy="45"/>
    <camera name="side" pos="0 -1.1 0.3325" xyaxes="1 0 0 0 0.0182 0.9998" fovy="45"/>
  </worldbody>
</mujoco>
