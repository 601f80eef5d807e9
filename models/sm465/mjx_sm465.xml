<mujoco model="mjx_sm465">
  <compiler angle="radian"/>

  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <default>
    <default class="sm465">
      <default class="sm465_visual">
        <geom contype="0" conaffinity="0" group="2" density="0"/>
      </default>
      <default class="sm465_collision">
        <geom contype="0" conaffinity="0" group="3" solref="0.004" rgba="0.3 0.8 0.35 0.5" density="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="countershaft" shininess="0.6" rgba="0.95 0.55 0.15 1"/>
    <material name="case" shininess="0.6" rgba="0.35 0.55 0.85 0.3"/>
    <material name="mainshaft" shininess="0.6" rgba="0.78 0.22 0.2 1"/>
    <mesh name="countershaft_visual" content_type="model/stl" file="assets/countershaft_visual.stl"/>
    <mesh name="mjx_countershaft_00" content_type="model/stl" file="assets/mjx_countershaft_00.stl"/>
    <mesh name="mjx_countershaft_01" content_type="model/stl" file="assets/mjx_countershaft_01.stl"/>
    <mesh name="mjx_countershaft_02" content_type="model/stl" file="assets/mjx_countershaft_02.stl"/>
    <mesh name="mjx_countershaft_03" content_type="model/stl" file="assets/mjx_countershaft_03.stl"/>
    <mesh name="mjx_countershaft_04" content_type="model/stl" file="assets/mjx_countershaft_04.stl"/>
    <mesh name="mjx_countershaft_05" content_type="model/stl" file="assets/mjx_countershaft_05.stl"/>
    <mesh name="case_visual" content_type="model/stl" file="assets/case_visual.stl"/>
    <mesh name="mjx_case_02" content_type="model/stl" file="assets/mjx_case_02.stl"/>
    <mesh name="mjx_case_03" content_type="model/stl" file="assets/mjx_case_03.stl"/>
    <mesh name="mjx_case_04" content_type="model/stl" file="assets/mjx_case_04.stl"/>
    <mesh name="mjx_case_05" content_type="model/stl" file="assets/mjx_case_05.stl"/>
    <mesh name="mjx_case_06" content_type="model/stl" file="assets/mjx_case_06.stl"/>
    <mesh name="mjx_case_07" content_type="model/stl" file="assets/mjx_case_07.stl"/>
    <mesh name="mjx_case_08" content_type="model/stl" file="assets/mjx_case_08.stl"/>
    <mesh name="mjx_case_09" content_type="model/stl" file="assets/mjx_case_09.stl"/>
    <mesh name="mjx_case_10" content_type="model/stl" file="assets/mjx_case_10.stl"/>
    <mesh name="mjx_case_11" content_type="model/stl" file="assets/mjx_case_11.stl"/>
    <mesh name="mjx_case_12" content_type="model/stl" file="assets/mjx_case_12.stl"/>
    <mesh name="mjx_case_13" content_type="model/stl" file="assets/mjx_case_13.stl"/>
    <mesh name="mjx_case_14" content_type="model/stl" file="assets/mjx_case_14.stl"/>
    <mesh name="mjx_case_15" content_type="model/stl" file="assets/mjx_case_15.stl"/>
    <mesh name="mjx_case_16" content_type="model/stl" file="assets/mjx_case_16.stl"/>
    <mesh name="mjx_case_17" content_type="model/stl" file="assets/mjx_case_17.stl"/>
    <mesh name="mjx_case_18" content_type="model/stl" file="assets/mjx_case_18.stl"/>
    <mesh name="mjx_case_19" content_type="model/stl" file="assets/mjx_case_19.stl"/>
    <mesh name="mjx_case_20" content_type="model/stl" file="assets/mjx_case_20.stl"/>
    <mesh name="mjx_case_21" content_type="model/stl" file="assets/mjx_case_21.stl"/>
    <mesh name="mjx_case_22" content_type="model/stl" file="assets/mjx_case_22.stl"/>
    <mesh name="mjx_case_23" content_type="model/stl" file="assets/mjx_case_23.stl"/>
    <mesh name="mjx_case_24" content_type="model/stl" file="assets/mjx_case_24.stl"/>
    <mesh name="mjx_case_25" content_type="model/stl" file="assets/mjx_case_25.stl"/>
    <mesh name="mjx_case_26" content_type="model/stl" file="assets/mjx_case_26.stl"/>
    <mesh name="mjx_case_27" content_type="model/stl" file="assets/mjx_case_27.stl"/>
    <mesh name="mjx_case_28" content_type="model/stl" file="assets/mjx_case_28.stl"/>
    <mesh name="mainshaft_visual" content_type="model/stl" file="assets/mainshaft_visual.stl"/>
    <mesh name="mjx_mainshaft_00" content_type="model/stl" file="assets/mjx_mainshaft_00.stl"/>
    <mesh name="mjx_mainshaft_01" content_type="model/stl" file="assets/mjx_mainshaft_01.stl"/>
    <mesh name="mjx_mainshaft_02" content_type="model/stl" file="assets/mjx_mainshaft_02.stl"/>
    <mesh name="mjx_mainshaft_03" content_type="model/stl" file="assets/mjx_mainshaft_03.stl"/>
    <mesh name="mjx_mainshaft_04" content_type="model/stl" file="assets/mjx_mainshaft_04.stl"/>
    <mesh name="mjx_mainshaft_05" content_type="model/stl" file="assets/mjx_mainshaft_05.stl"/>
    <mesh name="mjx_mainshaft_06" content_type="model/stl" file="assets/mjx_mainshaft_06.stl"/>
    <mesh name="mjx_mainshaft_07" content_type="model/stl" file="assets/mjx_mainshaft_07.stl"/>
    <mesh name="mjx_mainshaft_08" content_type="model/stl" file="assets/mjx_mainshaft_08.stl"/>
  </asset>

  <worldbody>
    <body name="countershaft" pos="0 0 0.1125" quat="0 -0.707107 0 0.707107">
      <geom name="countershaft_visual" class="sm465_visual" type="mesh" material="countershaft" mesh="countershaft_visual"/>
      <geom name="mjx_countershaft_00" class="sm465_collision" type="mesh" mesh="mjx_countershaft_00"/>
      <geom name="mjx_countershaft_01" class="sm465_collision" pos="0.0004 -0.0005 -0.1145" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_01"/>
      <geom name="mjx_countershaft_02" class="sm465_collision" pos="0 0 -0.0515" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_02"/>
      <geom name="mjx_countershaft_03" class="sm465_collision" pos="0 -0.0003 -0.0185" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_03"/>
      <geom name="mjx_countershaft_04" class="sm465_collision" pos="-0.0005 -0.0004 0.0065" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_04"/>
      <geom name="mjx_countershaft_05" class="sm465_collision" pos="-0.0005 -0.0004 0.1225" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_05"/>
    </body>
    <body name="case">
      <geom name="case_visual" class="sm465_visual" pos="0 0 0.15" quat="1 0 0 0" type="mesh" material="case" mesh="case_visual"/>
      <geom name="mjx_case_00" class="sm465_collision" size="0.14 0.105 0.0125" type="box"/>
      <geom name="mjx_case_01" class="sm465_collision" size="0.0125 0.0390688 0.1625" pos="0.1525 -0.0659312 0.15" type="box"/>
      <geom name="mjx_case_02" class="sm465_collision" pos="0.1525 0.0686 0.15" type="mesh" mesh="mjx_case_02"/>
      <geom name="mjx_case_03" class="sm465_collision" pos="0.1525 -0.0202 0.0352" quat="1 0 0 0" type="mesh" mesh="mjx_case_03"/>
      <geom name="mjx_case_04" class="sm465_collision" pos="0.1525 -0.0202 0.17" quat="1 0 0 0" type="mesh" mesh="mjx_case_04"/>
      <geom name="mjx_case_05" class="sm465_collision" pos="0.1525 -0.0202 0.2848" quat="1 0 0 0" type="mesh" mesh="mjx_case_05"/>
      <geom name="mjx_case_06" class="sm465_collision" pos="0.1525 -0.0019 0.0312" quat="1 0 0 0" type="mesh" mesh="mjx_case_06"/>
      <geom name="mjx_case_07" class="sm465_collision" pos="0.1525 -0.0019 0.17" quat="1 0 0 0" type="mesh" mesh="mjx_case_07"/>
      <geom name="mjx_case_08" class="sm465_collision" pos="0.1525 -0.0019 0.2888" quat="1 0 0 0" type="mesh" mesh="mjx_case_08"/>
      <geom name="mjx_case_09" class="sm465_collision" pos="0.1525 0.0209 0.0381" quat="1 0 0 0" type="mesh" mesh="mjx_case_09"/>
      <geom name="mjx_case_10" class="sm465_collision" pos="0.1525 0.0209 0.17" quat="1 0 0 0" type="mesh" mesh="mjx_case_10"/>
      <geom name="mjx_case_11" class="sm465_collision" pos="0.1525 0.0209 0.2819" quat="1 0 0 0" type="mesh" mesh="mjx_case_11"/>
      <geom name="mjx_case_12" class="sm465_collision" pos="0.1525 0.0358 0.17" quat="1 0 0 0" type="mesh" mesh="mjx_case_12"/>
      <geom name="mjx_case_13" class="sm465_collision" pos="0.1525 0.0358 0.2729" quat="1 0 0 0" type="mesh" mesh="mjx_case_13"/>
      <geom name="mjx_case_14" class="sm465_collision" pos="-0.1525 -0.0659 0.15" type="mesh" mesh="mjx_case_14"/>
      <geom name="mjx_case_15" class="sm465_collision" pos="-0.1525 0.0706 0.15" type="mesh" mesh="mjx_case_15"/>
      <geom name="mjx_case_16" class="sm465_collision" pos="-0.1525 -0.0328 0.2749" quat="1 0 0 0" type="mesh" mesh="mjx_case_16"/>
      <geom name="mjx_case_17" class="sm465_collision" pos="-0.1525 -0.0202 0.0352" quat="1 0 0 0" type="mesh" mesh="mjx_case_17"/>
      <geom name="mjx_case_18" class="sm465_collision" pos="-0.1525 -0.0202 0.17" quat="1 0 0 0" type="mesh" mesh="mjx_case_18"/>
      <geom name="mjx_case_19" class="sm465_collision" pos="-0.1525 -0.0202 0.2848" quat="1 0 0 0" type="mesh" mesh="mjx_case_19"/>
      <geom name="mjx_case_20" class="sm465_collision" pos="-0.1525 -0.0019 0.0312" quat="1 0 0 0" type="mesh" mesh="mjx_case_20"/>
      <geom name="mjx_case_21" class="sm465_collision" pos="-0.1525 -0.0019 0.17" quat="1 0 0 0" type="mesh" mesh="mjx_case_21"/>
      <geom name="mjx_case_22" class="sm465_collision" pos="-0.1525 -0.0019 0.2888" quat="1 0 0 0" type="mesh" mesh="mjx_case_22"/>
      <geom name="mjx_case_23" class="sm465_collision" pos="-0.1525 0.0209 0.0381" quat="1 0 0 0" type="mesh" mesh="mjx_case_23"/>
      <geom name="mjx_case_24" class="sm465_collision" pos="-0.1525 0.0209 0.17" quat="1 0 0 0" type="mesh" mesh="mjx_case_24"/>
      <geom name="mjx_case_25" class="sm465_collision" pos="-0.1525 0.0209 0.2819" quat="1 0 0 0" type="mesh" mesh="mjx_case_25"/>
      <geom name="mjx_case_26" class="sm465_collision" pos="-0.1525 0.0341 0.0414" quat="1 0 0 0" type="mesh" mesh="mjx_case_26"/>
      <geom name="mjx_case_27" class="sm465_collision" pos="-0.1525 0.0349 0.17" quat="1 0 0 0" type="mesh" mesh="mjx_case_27"/>
      <geom name="mjx_case_28" class="sm465_collision" pos="-0.1525 0.0355 0.2749" quat="1 0 0 0" type="mesh" mesh="mjx_case_28"/>
      <geom name="mjx_case_29" class="sm465_collision" size="0.0105 0.0125 0.15" pos="-0.1295 -0.0925 0.1625" type="box"/>
      <geom name="mjx_case_30" class="sm465_collision" size="0.0805 0.0125 0.15" pos="0.0595 -0.0925 0.1625" type="box"/>
      <geom name="mjx_case_31" class="sm465_collision" size="0.049 0.0125 0.01125" pos="-0.07 -0.0925 0.02375" type="box"/>
      <geom name="mjx_case_32" class="sm465_collision" size="0.049 0.0125 0.07125" pos="-0.07 -0.0925 0.24125" type="box"/>
      <geom name="mjx_case_33" class="sm465_collision" size="0.0105 0.0125 0.15" pos="-0.1295 0.0925 0.1625" type="box"/>
      <geom name="mjx_case_34" class="sm465_collision" size="0.0805 0.0125 0.15" pos="0.0595 0.0925 0.1625" type="box"/>
      <geom name="mjx_case_35" class="sm465_collision" size="0.049 0.0125 0.01125" pos="-0.07 0.0925 0.02375" type="box"/>
      <geom name="mjx_case_36" class="sm465_collision" size="0.049 0.0125 0.07125" pos="-0.07 0.0925 0.24125" type="box"/>
    </body>
    <body name="mainshaft" pos="0.08 0 0.2375" quat="0.707107 0 0.707107 0">
      <inertial pos="0 0 -0.0334139" mass="14.0241" diaginertia="0.0713564 0.0713564 0.0193406"/>
      <joint name="mainshaft_free" type="free"/>
      <geom name="mainshaft_visual" class="sm465_visual" type="mesh" material="mainshaft" mesh="mainshaft_visual"/>
      <geom name="mjx_mainshaft_00" class="sm465_collision" type="mesh" mesh="mjx_mainshaft_00"/>
      <geom name="mjx_mainshaft_01" class="sm465_collision" pos="-0.0001 -0.0004 -0.141" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_01"/>
      <geom name="mjx_mainshaft_02" class="sm465_collision" pos="-0.0004 0 -0.122" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_02"/>
      <geom name="mjx_mainshaft_03" class="sm465_collision" pos="-0.0001 -0.0004 -0.0905" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_03"/>
      <geom name="mjx_mainshaft_04" class="sm465_collision" pos="0 0 -0.0615" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_04"/>
      <geom name="mjx_mainshaft_05" class="sm465_collision" pos="-0.0005 -0.0001 -0.045" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_05"/>
      <geom name="mjx_mainshaft_06" class="sm465_collision" pos="-0.0004 0 -0.0135" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_06"/>
      <geom name="mjx_mainshaft_07" class="sm465_collision" pos="-0.0005 -0.0001 0.018" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_07"/>
      <geom name="mjx_mainshaft_08" class="sm465_collision" pos="-0.0003 -0.0002 0.0345" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_08"/>
    </body>
  </worldbody>

  <contact>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_00" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_00"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_01" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_01"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_02" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_02"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_03" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_03"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_04" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_04"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_05"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_05"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_05"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_05"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_05"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_05"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_05"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_05"/>
    <pair geom1="mjx_countershaft_05" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_05"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_00"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_00"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_00"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_00"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_00"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_00"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_00"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_00"/>
    <pair geom1="mjx_case_00" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_00"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_01"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_01"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_01"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_01"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_01"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_01"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_01"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_01"/>
    <pair geom1="mjx_case_01" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_01"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_02"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_02"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_02"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_02"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_02"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_02"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_02"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_02"/>
    <pair geom1="mjx_case_02" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_02"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_03"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_03"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_03"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_03"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_03"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_03"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_03"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_03"/>
    <pair geom1="mjx_case_03" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_03"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_04"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_04"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_04"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_04"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_04"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_04"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_04"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_04"/>
    <pair geom1="mjx_case_04" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_04"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_05"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_05"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_05"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_05"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_05"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_05"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_05"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_05"/>
    <pair geom1="mjx_case_05" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_05"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_06"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_06"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_06"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_06"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_06"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_06"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_06"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_06"/>
    <pair geom1="mjx_case_06" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_06"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_07"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_07"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_07"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_07"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_07"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_07"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_07"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_07"/>
    <pair geom1="mjx_case_07" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_07"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_08"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_08"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_08"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_08"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_08"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_08"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_08"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_08"/>
    <pair geom1="mjx_case_08" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_08"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_09"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_09"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_09"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_09"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_09"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_09"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_09"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_09"/>
    <pair geom1="mjx_case_09" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_09"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_10"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_10"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_10"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_10"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_10"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_10"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_10"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_10"/>
    <pair geom1="mjx_case_10" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_10"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_11"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_11"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_11"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_11"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_11"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_11"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_11"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_11"/>
    <pair geom1="mjx_case_11" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_11"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_12"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_12"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_12"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_12"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_12"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_12"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_12"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_12"/>
    <pair geom1="mjx_case_12" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_12"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_13"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_13"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_13"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_13"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_13"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_13"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_13"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_13"/>
    <pair geom1="mjx_case_13" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_13"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_14"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_14"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_14"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_14"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_14"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_14"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_14"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_14"/>
    <pair geom1="mjx_case_14" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_14"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_15"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_15"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_15"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_15"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_15"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_15"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_15"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_15"/>
    <pair geom1="mjx_case_15" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_15"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_16"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_16"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_16"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_16"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_16"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_16"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_16"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_16"/>
    <pair geom1="mjx_case_16" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_16"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_17"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_17"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_17"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_17"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_17"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_17"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_17"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_17"/>
    <pair geom1="mjx_case_17" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_17"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_18"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_18"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_18"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_18"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_18"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_18"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_18"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_18"/>
    <pair geom1="mjx_case_18" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_18"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_19"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_19"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_19"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_19"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_19"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_19"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_19"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_19"/>
    <pair geom1="mjx_case_19" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_19"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_20"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_20"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_20"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_20"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_20"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_20"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_20"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_20"/>
    <pair geom1="mjx_case_20" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_20"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_21"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_21"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_21"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_21"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_21"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_21"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_21"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_21"/>
    <pair geom1="mjx_case_21" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_21"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_22"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_22"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_22"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_22"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_22"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_22"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_22"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_22"/>
    <pair geom1="mjx_case_22" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_22"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_23"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_23"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_23"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_23"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_23"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_23"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_23"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_23"/>
    <pair geom1="mjx_case_23" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_23"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_24"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_24"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_24"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_24"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_24"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_24"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_24"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_24"/>
    <pair geom1="mjx_case_24" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_24"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_25"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_25"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_25"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_25"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_25"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_25"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_25"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_25"/>
    <pair geom1="mjx_case_25" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_25"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_26"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_26"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_26"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_26"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_26"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_26"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_26"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_26"/>
    <pair geom1="mjx_case_26" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_26"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_27"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_27"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_27"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_27"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_27"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_27"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_27"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_27"/>
    <pair geom1="mjx_case_27" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_27"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_28"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_28"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_28"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_28"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_28"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_28"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_28"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_28"/>
    <pair geom1="mjx_case_28" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_28"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_29"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_29"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_29"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_29"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_29"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_29"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_29"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_29"/>
    <pair geom1="mjx_case_29" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_29"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_30"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_30"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_30"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_30"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_30"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_30"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_30"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_30"/>
    <pair geom1="mjx_case_30" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_30"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_31"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_31"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_31"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_31"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_31"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_31"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_31"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_31"/>
    <pair geom1="mjx_case_31" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_31"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_32"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_32"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_32"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_32"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_32"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_32"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_32"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_32"/>
    <pair geom1="mjx_case_32" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_32"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_33"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_33"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_33"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_33"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_33"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_33"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_33"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_33"/>
    <pair geom1="mjx_case_33" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_33"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_34"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_34"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_34"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_34"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_34"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_34"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_34"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_34"/>
    <pair geom1="mjx_case_34" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_34"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_35"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_35"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_35"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_35"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_35"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_35"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_35"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_35"/>
    <pair geom1="mjx_case_35" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_35"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_case_36"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_case_36"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_case_36"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_case_36"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_case_36"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_case_36"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_case_36"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_case_36"/>
    <pair geom1="mjx_case_36" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_case_36"/>
  </contact>

  <keyframe>
    <key name="start"/>
    <key name="goal" qpos="0 0 0.5 1 0 0 0"/>
  </keyframe>
</mujoco>
