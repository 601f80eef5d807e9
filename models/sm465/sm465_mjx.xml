<mujoco model="sm465_mjx">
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
        <pair solref="0.004"/>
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
    <mesh name="case_visual" content_type="model/stl" file="assets/case_visual.stl"/>
    <mesh name="mainshaft_visual" content_type="model/stl" file="assets/mainshaft_visual.stl"/>
    <mesh name="mjx_mainshaft_00" content_type="model/stl" file="assets/mjx_mainshaft_00.stl"/>
    <mesh name="mjx_mainshaft_01" content_type="model/stl" file="assets/mjx_mainshaft_01.stl"/>
    <mesh name="mjx_mainshaft_02" content_type="model/stl" file="assets/mjx_mainshaft_02.stl"/>
    <mesh name="mjx_mainshaft_03" content_type="model/stl" file="assets/mjx_mainshaft_03.stl"/>
    <mesh name="mjx_mainshaft_04" content_type="model/stl" file="assets/mjx_mainshaft_04.stl"/>
    <mesh name="mjx_mainshaft_05" content_type="model/stl" file="assets/mjx_mainshaft_05.stl"/>
    <mesh name="mjx_mainshaft_06" content_type="model/stl" file="assets/mjx_mainshaft_06.stl"/>
    <mesh name="mjx_mainshaft_08" content_type="model/stl" file="assets/mjx_mainshaft_08.stl"/>
  </asset>

  <worldbody>
    <frame name="sm465">
      <site name="sm465_start" pos="0.08 0 0.25" quat="0.707107 0 0.707107 0" group="4" rgba="0.95 0.85 0.1 0.4"/>
      <site name="sm465_goal" pos="0 0 0.5125" group="4" rgba="0.95 0.85 0.1 0.4"/>
      <body name="countershaft" pos="0 0 0.125" quat="0 -0.707107 0 0.707107">
        <inertial pos="0 0 0.0103093" quat="0.5 -0.5 -0.5 -0.5" mass="12.588" diaginertia="0.0223753 0.0972406 0.0972406"/>
        <geom name="countershaft_visual" class="sm465_visual" type="mesh" material="countershaft" mesh="countershaft_visual"/>
        <geom name="mjx_countershaft_00" class="sm465_collision" type="mesh" mesh="mjx_countershaft_00"/>
        <geom name="mjx_countershaft_01" class="sm465_collision" pos="0.0004 -0.0005 -0.1145" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_01"/>
        <geom name="mjx_countershaft_02" class="sm465_collision" pos="0 0 -0.0515" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_02"/>
        <geom name="mjx_countershaft_03" class="sm465_collision" pos="0 -0.0003 -0.0185" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_03"/>
        <geom name="mjx_countershaft_04" class="sm465_collision" pos="-0.0005 -0.0004 0.0065" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_04"/>
        <geom name="mjx_countershaft_05" class="sm465_collision" pos="-0.0005 -0.0004 0.1225" quat="1 0 0 0" type="mesh" mesh="mjx_countershaft_04"/>
      </body>
      <body name="case">
        <inertial pos="0.00583836 0 0.144044" quat="0.036091 -0.036091 -0.706185 -0.706185" mass="57.1044" diaginertia="0.980747 1.07623 1.36271"/>
        <geom name="case_visual" class="sm465_visual" pos="0 0 0.1625" quat="1 0 0 0" type="mesh" material="case" mesh="case_visual"/>
        <geom name="case_base" class="sm465_collision" size="0.14 0.105 0.0125" pos="0 0 0.0125" type="box"/>
        <geom name="case_end_px_counter_00" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 0.039645 0.142195" quat="-0.392847 -0.587938 0.392847 0.587938" type="box"/>
        <geom name="case_end_px_counter_01" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="0.1525 0.0338704 0.15887" quat="0.270598 0.653281 -0.270598 -0.653281" type="box"/>
        <geom name="case_end_px_counter_02" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 0.0171948 0.164645" quat="-0.13795 -0.69352 0.13795 0.69352" type="box"/>
        <geom name="case_end_px_counter_03" class="sm465_collision" size="0.0125 0.00795649 0.000384294" pos="0.1525 0 0.164616" type="box"/>
        <geom name="case_end_px_counter_04" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 -0.0171948 0.164645" quat="0.69352 0.13795 0.69352 0.13795" type="box"/>
        <geom name="case_end_px_counter_05" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="0.1525 -0.0338704 0.15887" quat="-0.270598 0.653281 0.270598 -0.653281" type="box"/>
        <geom name="case_end_px_counter_06" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 -0.039645 0.142195" quat="0.587938 0.392847 0.587938 0.392847" type="box"/>
        <geom name="case_end_px_counter_07" class="sm465_collision" size="0.0125 0.000384294 0.00795649" pos="0.1525 -0.0396157 0.125" type="box"/>
        <geom name="case_end_px_counter_08" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 -0.039645 0.107805" quat="-0.392847 -0.587938 0.392847 0.587938" type="box"/>
        <geom name="case_end_px_counter_09" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="0.1525 -0.0338704 0.0911296" quat="-0.270598 -0.653281 0.270598 0.653281" type="box"/>
        <geom name="case_end_px_counter_10" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 -0.0171948 0.085355" quat="-0.13795 -0.69352 0.13795 0.69352" type="box"/>
        <geom name="case_end_px_counter_11" class="sm465_collision" size="0.0125 0.00795649 0.000384294" pos="0.1525 0 0.0853843" type="box"/>
        <geom name="case_end_px_counter_12" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 0.0171948 0.085355" quat="-0.13795 0.69352 0.13795 -0.69352" type="box"/>
        <geom name="case_end_px_counter_13" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="0.1525 0.0338704 0.0911296" quat="0.653281 0.270598 -0.653281 -0.270598" type="box"/>
        <geom name="case_end_px_counter_14" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 0.039645 0.107805" quat="0.587938 0.392847 0.587938 0.392847" type="box"/>
        <geom name="case_end_px_counter_15" class="sm465_collision" size="0.0125 0.000384294 0.00795649" pos="0.1525 0.0396157 0.125" type="box"/>
        <geom name="case_end_px_main_00" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 0.039645 0.257195" quat="-0.392847 -0.587938 0.392847 0.587938" type="box"/>
        <geom name="case_end_px_main_01" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="0.1525 0.0338704 0.27387" quat="-0.270598 -0.653281 0.270598 0.653281" type="box"/>
        <geom name="case_end_px_main_02" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 0.0171948 0.279645" quat="-0.13795 -0.69352 0.13795 0.69352" type="box"/>
        <geom name="case_end_px_main_03" class="sm465_collision" size="0.0125 0.00795649 0.000384294" pos="0.1525 0 0.279616" type="box"/>
        <geom name="case_end_px_main_04" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 -0.0171948 0.279645" quat="0.69352 0.13795 -0.69352 -0.13795" type="box"/>
        <geom name="case_end_px_main_05" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="0.1525 -0.0338704 0.27387" quat="0.653281 0.270598 0.653281 0.270598" type="box"/>
        <geom name="case_end_px_main_06" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 -0.039645 0.257195" quat="-0.392847 0.587938 0.392847 -0.587938" type="box"/>
        <geom name="case_end_px_main_07" class="sm465_collision" size="0.0125 0.000384294 0.00795649" pos="0.1525 -0.0396157 0.24" type="box"/>
        <geom name="case_end_px_main_08" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 -0.039645 0.222805" quat="0.392847 0.587938 -0.392847 -0.587938" type="box"/>
        <geom name="case_end_px_main_09" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="0.1525 -0.0338704 0.20613" quat="0.270598 0.653281 -0.270598 -0.653281" type="box"/>
        <geom name="case_end_px_main_10" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 -0.0171948 0.200355" quat="0.69352 -0.13795 -0.69352 0.13795" type="box"/>
        <geom name="case_end_px_main_11" class="sm465_collision" size="0.0125 0.00795649 0.000384294" pos="0.1525 0 0.200384" type="box"/>
        <geom name="case_end_px_main_12" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 0.0171948 0.200355" quat="-0.13795 0.69352 0.13795 -0.69352" type="box"/>
        <geom name="case_end_px_main_13" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="0.1525 0.0338704 0.20613" quat="0.653281 0.270598 -0.653281 -0.270598" type="box"/>
        <geom name="case_end_px_main_14" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="0.1525 0.039645 0.222805" quat="0.587938 0.392847 0.587938 0.392847" type="box"/>
        <geom name="case_end_px_main_15" class="sm465_collision" size="0.0125 0.000384294 0.00795649" pos="0.1525 0.0396157 0.24" type="box"/>
        <geom name="case_end_px_ny" class="sm465_collision" size="0.0125 0.0325 0.1625" pos="0.1525 -0.0725 0.1625" type="box"/>
        <geom name="case_end_px_py" class="sm465_collision" size="0.0125 0.0325 0.1625" pos="0.1525 0.0725 0.1625" type="box"/>
        <geom name="case_end_px_low" class="sm465_collision" size="0.0125 0.04 0.0425" pos="0.1525 0 0.0425" type="box"/>
        <geom name="case_end_px_mid" class="sm465_collision" size="0.0125 0.04 0.0175" pos="0.1525 0 0.1825" type="box"/>
        <geom name="case_end_px_high" class="sm465_collision" size="0.0125 0.04 0.0225" pos="0.1525 0 0.3025" type="box"/>
        <geom name="case_end_nx_counter_00" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 0.039645 0.142195" quat="-0.392847 -0.587938 0.392847 0.587938" type="box"/>
        <geom name="case_end_nx_counter_01" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="-0.1525 0.0338704 0.15887" quat="0.270598 0.653281 -0.270598 -0.653281" type="box"/>
        <geom name="case_end_nx_counter_02" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 0.0171948 0.164645" quat="0.69352 -0.13795 -0.69352 0.13795" type="box"/>
        <geom name="case_end_nx_counter_03" class="sm465_collision" size="0.0125 0.00795649 0.000384294" pos="-0.1525 0 0.164616" type="box"/>
        <geom name="case_end_nx_counter_04" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 -0.0171948 0.164645" quat="0.69352 0.13795 0.69352 0.13795" type="box"/>
        <geom name="case_end_nx_counter_05" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="-0.1525 -0.0338704 0.15887" quat="0.653281 0.270598 0.653281 0.270598" type="box"/>
        <geom name="case_end_nx_counter_06" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 -0.039645 0.142195" quat="0.587938 0.392847 0.587938 0.392847" type="box"/>
        <geom name="case_end_nx_counter_07" class="sm465_collision" size="0.0125 0.000384294 0.00795649" pos="-0.1525 -0.0396157 0.125" type="box"/>
        <geom name="case_end_nx_counter_08" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 -0.039645 0.107805" quat="0.392847 0.587938 -0.392847 -0.587938" type="box"/>
        <geom name="case_end_nx_counter_09" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="-0.1525 -0.0338704 0.0911296" quat="0.653281 -0.270598 -0.653281 0.270598" type="box"/>
        <geom name="case_end_nx_counter_10" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 -0.0171948 0.085355" quat="0.69352 -0.13795 -0.69352 0.13795" type="box"/>
        <geom name="case_end_nx_counter_11" class="sm465_collision" size="0.0125 0.00795649 0.000384294" pos="-0.1525 0 0.0853843" type="box"/>
        <geom name="case_end_nx_counter_12" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 0.0171948 0.085355" quat="0.69352 0.13795 0.69352 0.13795" type="box"/>
        <geom name="case_end_nx_counter_13" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="-0.1525 0.0338704 0.0911296" quat="0.653281 0.270598 0.653281 0.270598" type="box"/>
        <geom name="case_end_nx_counter_14" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 0.039645 0.107805" quat="0.587938 0.392847 0.587938 0.392847" type="box"/>
        <geom name="case_end_nx_counter_15" class="sm465_collision" size="0.0125 0.000384294 0.00795649" pos="-0.1525 0.0396157 0.125" type="box"/>
        <geom name="case_end_nx_main_00" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 0.039645 0.257195" quat="-0.392847 -0.587938 0.392847 0.587938" type="box"/>
        <geom name="case_end_nx_main_01" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="-0.1525 0.0338704 0.27387" quat="0.270598 0.653281 -0.270598 -0.653281" type="box"/>
        <geom name="case_end_nx_main_02" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 0.0171948 0.279645" quat="0.13795 0.69352 -0.13795 -0.69352" type="box"/>
        <geom name="case_end_nx_main_03" class="sm465_collision" size="0.0125 0.00795649 0.000384294" pos="-0.1525 0 0.279616" type="box"/>
        <geom name="case_end_nx_main_04" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 -0.0171948 0.279645" quat="0.69352 0.13795 -0.69352 -0.13795" type="box"/>
        <geom name="case_end_nx_main_05" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="-0.1525 -0.0338704 0.27387" quat="0.653281 0.270598 0.653281 0.270598" type="box"/>
        <geom name="case_end_nx_main_06" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 -0.039645 0.257195" quat="-0.392847 0.587938 0.392847 -0.587938" type="box"/>
        <geom name="case_end_nx_main_07" class="sm465_collision" size="0.0125 0.000384294 0.00795649" pos="-0.1525 -0.0396157 0.24" type="box"/>
        <geom name="case_end_nx_main_08" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 -0.039645 0.222805" quat="-0.392847 -0.587938 0.392847 0.587938" type="box"/>
        <geom name="case_end_nx_main_09" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="-0.1525 -0.0338704 0.20613" quat="0.270598 0.653281 -0.270598 -0.653281" type="box"/>
        <geom name="case_end_nx_main_10" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 -0.0171948 0.200355" quat="0.69352 -0.13795 -0.69352 0.13795" type="box"/>
        <geom name="case_end_nx_main_11" class="sm465_collision" size="0.0125 0.00795649 0.000384294" pos="-0.1525 0 0.200384" type="box"/>
        <geom name="case_end_nx_main_12" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 0.0171948 0.200355" quat="-0.13795 0.69352 0.13795 -0.69352" type="box"/>
        <geom name="case_end_nx_main_13" class="sm465_collision" size="0.00866857 0.00938533 0.0125" pos="-0.1525 0.0338704 0.20613" quat="0.653281 0.270598 0.653281 0.270598" type="box"/>
        <geom name="case_end_nx_main_14" class="sm465_collision" size="0.0039759 0.00867091 0.0125" pos="-0.1525 0.039645 0.222805" quat="0.587938 0.392847 0.587938 0.392847" type="box"/>
        <geom name="case_end_nx_main_15" class="sm465_collision" size="0.0125 0.000384294 0.00795649" pos="-0.1525 0.0396157 0.24" type="box"/>
        <geom name="case_end_nx_ny" class="sm465_collision" size="0.0125 0.0325 0.1625" pos="-0.1525 -0.0725 0.1625" type="box"/>
        <geom name="case_end_nx_py" class="sm465_collision" size="0.0125 0.0325 0.1625" pos="-0.1525 0.0725 0.1625" type="box"/>
        <geom name="case_end_nx_low" class="sm465_collision" size="0.0125 0.04 0.0425" pos="-0.1525 0 0.0425" type="box"/>
        <geom name="case_end_nx_mid" class="sm465_collision" size="0.0125 0.04 0.0175" pos="-0.1525 0 0.1825" type="box"/>
        <geom name="case_end_nx_high" class="sm465_collision" size="0.0125 0.04 0.0225" pos="-0.1525 0 0.3025" type="box"/>
        <geom name="case_side_ny_front" class="sm465_collision" size="0.0105 0.0125 0.15" pos="-0.1295 -0.0925 0.175" type="box"/>
        <geom name="case_side_ny_rear" class="sm465_collision" size="0.0805 0.0125 0.15" pos="0.0595 -0.0925 0.175" type="box"/>
        <geom name="case_side_ny_sill" class="sm465_collision" size="0.049 0.0125 0.01125" pos="-0.07 -0.0925 0.03625" type="box"/>
        <geom name="case_side_ny_lintel" class="sm465_collision" size="0.049 0.0125 0.07125" pos="-0.07 -0.0925 0.25375" type="box"/>
        <geom name="case_side_py_front" class="sm465_collision" size="0.0105 0.0125 0.15" pos="-0.1295 0.0925 0.175" type="box"/>
        <geom name="case_side_py_rear" class="sm465_collision" size="0.0805 0.0125 0.15" pos="0.0595 0.0925 0.175" type="box"/>
        <geom name="case_side_py_sill" class="sm465_collision" size="0.049 0.0125 0.01125" pos="-0.07 0.0925 0.03625" type="box"/>
        <geom name="case_side_py_lintel" class="sm465_collision" size="0.049 0.0125 0.07125" pos="-0.07 0.0925 0.25375" type="box"/>
      </body>
      <body name="mainshaft" pos="0.08 0 0.25" quat="0.707107 0 0.707107 0">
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
        <geom name="mjx_mainshaft_07" class="sm465_collision" pos="-0.0005 -0.0001 0.018" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_05"/>
        <geom name="mjx_mainshaft_08" class="sm465_collision" pos="-0.0003 -0.0002 0.0345" quat="1 0 0 0" type="mesh" mesh="mjx_mainshaft_08"/>
      </body>
    </frame>
  </worldbody>

  <contact>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_00" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_00"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_01" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_01"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_02" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_02"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_03" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_03"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_04" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_04"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="mjx_countershaft_05" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-mjx_countershaft_05"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_base"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_base"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_base"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_base"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_base"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_base"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_base"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_base"/>
    <pair class="sm465_collision" geom1="case_base" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_base"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_00" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_01" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_02" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_03" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_04" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_05" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_06" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_07" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_08" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_09" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_10" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_11" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_12" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_13" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_14" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_counter_15" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_00" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_00"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_01" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_01"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_02" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_02"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_03" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_03"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_04" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_04"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_05" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_05"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_06" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_06"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_07" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_07"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_08" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_08"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_09" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_09"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_10" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_10"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_11" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_11"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_12" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_12"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_13" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_13"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_14" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_14"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_main_15" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_main_15"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_ny" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_ny"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_py" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_py"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_low" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_low"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_mid" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_mid"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_px_high" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_px_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_00" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_01" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_02" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_03" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_04" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_05" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_06" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_07" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_08" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_09" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_10" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_11" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_12" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_13" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_14" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_counter_15" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_counter_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_00" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_00"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_01" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_01"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_02" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_02"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_03" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_03"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_04" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_04"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_05" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_05"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_06" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_06"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_07" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_07"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_08" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_08"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_09" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_09"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_10" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_10"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_11" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_11"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_12" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_12"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_13" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_13"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_14" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_14"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_main_15" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_main_15"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_ny" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_ny"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_py" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_py"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_low" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_low"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_mid" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_mid"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_end_nx_high" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_end_nx_high"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_front" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_side_ny_front"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_rear" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_side_ny_rear"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_sill" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_side_ny_sill"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_ny_lintel" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_side_ny_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_front" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_side_py_front"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_rear" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_side_py_rear"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_sill" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_side_py_sill"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_00" name="mjx_mainshaft_00-case_side_py_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_01" name="mjx_mainshaft_01-case_side_py_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_02" name="mjx_mainshaft_02-case_side_py_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_03" name="mjx_mainshaft_03-case_side_py_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_04" name="mjx_mainshaft_04-case_side_py_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_05" name="mjx_mainshaft_05-case_side_py_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_06" name="mjx_mainshaft_06-case_side_py_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_07" name="mjx_mainshaft_07-case_side_py_lintel"/>
    <pair class="sm465_collision" geom1="case_side_py_lintel" geom2="mjx_mainshaft_08" name="mjx_mainshaft_08-case_side_py_lintel"/>
  </contact>

  <keyframe>
    <key name="sm465_start"/>
    <key name="sm465_goal" qpos="0 0 0.5125 1 0 0 0"/>
  </keyframe>
</mujoco>
