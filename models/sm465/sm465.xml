<mujoco model="sm465">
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
        <geom group="3" solref="0.004" rgba="0.3 0.8 0.35 0.5" density="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="countershaft" shininess="0.6" rgba="0.95 0.55 0.15 1"/>
    <material name="case" shininess="0.6" rgba="0.35 0.55 0.85 0.3"/>
    <material name="mainshaft" shininess="0.6" rgba="0.78 0.22 0.2 1"/>
    <mesh name="countershaft_visual" content_type="model/stl" file="assets/countershaft_visual.stl"/>
    <mesh name="countershaft_core" content_type="model/stl" file="assets/countershaft_core.stl"/>
    <mesh name="countershaft_counter_1st" content_type="model/stl" file="assets/countershaft_counter_1st.stl"/>
    <mesh name="countershaft_counter_reverse" content_type="model/stl" file="assets/countershaft_counter_reverse.stl"/>
    <mesh name="countershaft_counter_2nd" content_type="model/stl" file="assets/countershaft_counter_2nd.stl"/>
    <mesh name="countershaft_counter_3rd" content_type="model/stl" file="assets/countershaft_counter_3rd.stl"/>
    <mesh name="countershaft_counter_drive" content_type="model/stl" file="assets/countershaft_counter_drive.stl"/>
    <mesh name="case_visual" content_type="model/stl" file="assets/case_visual.stl"/>
    <mesh name="case_end_px_00_below" content_type="model/stl" file="assets/case_end_px_00_below.stl"/>
    <mesh name="case_end_px_00_between" content_type="model/stl" file="assets/case_end_px_00_between.stl"/>
    <mesh name="case_end_px_00_above" content_type="model/stl" file="assets/case_end_px_00_above.stl"/>
    <mesh name="case_end_px_01_below" content_type="model/stl" file="assets/case_end_px_01_below.stl"/>
    <mesh name="case_end_px_01_between" content_type="model/stl" file="assets/case_end_px_01_between.stl"/>
    <mesh name="case_end_px_01_above" content_type="model/stl" file="assets/case_end_px_01_above.stl"/>
    <mesh name="case_end_px_02_below" content_type="model/stl" file="assets/case_end_px_02_below.stl"/>
    <mesh name="case_end_px_02_between" content_type="model/stl" file="assets/case_end_px_02_between.stl"/>
    <mesh name="case_end_px_02_above" content_type="model/stl" file="assets/case_end_px_02_above.stl"/>
    <mesh name="case_end_px_03_below" content_type="model/stl" file="assets/case_end_px_03_below.stl"/>
    <mesh name="case_end_px_03_between" content_type="model/stl" file="assets/case_end_px_03_between.stl"/>
    <mesh name="case_end_px_03_above" content_type="model/stl" file="assets/case_end_px_03_above.stl"/>
    <mesh name="case_end_px_04_below" content_type="model/stl" file="assets/case_end_px_04_below.stl"/>
    <mesh name="case_end_px_04_between" content_type="model/stl" file="assets/case_end_px_04_between.stl"/>
    <mesh name="case_end_px_04_above" content_type="model/stl" file="assets/case_end_px_04_above.stl"/>
    <mesh name="case_end_px_05_below" content_type="model/stl" file="assets/case_end_px_05_below.stl"/>
    <mesh name="case_end_px_05_between" content_type="model/stl" file="assets/case_end_px_05_between.stl"/>
    <mesh name="case_end_px_05_above" content_type="model/stl" file="assets/case_end_px_05_above.stl"/>
    <mesh name="case_end_px_06_below" content_type="model/stl" file="assets/case_end_px_06_below.stl"/>
    <mesh name="case_end_px_06_between" content_type="model/stl" file="assets/case_end_px_06_between.stl"/>
    <mesh name="case_end_px_06_above" content_type="model/stl" file="assets/case_end_px_06_above.stl"/>
    <mesh name="case_end_px_07_below" content_type="model/stl" file="assets/case_end_px_07_below.stl"/>
    <mesh name="case_end_px_07_between" content_type="model/stl" file="assets/case_end_px_07_between.stl"/>
    <mesh name="case_end_px_07_above" content_type="model/stl" file="assets/case_end_px_07_above.stl"/>
    <mesh name="case_end_px_08_below" content_type="model/stl" file="assets/case_end_px_08_below.stl"/>
    <mesh name="case_end_px_08_between" content_type="model/stl" file="assets/case_end_px_08_between.stl"/>
    <mesh name="case_end_px_08_above" content_type="model/stl" file="assets/case_end_px_08_above.stl"/>
    <mesh name="case_end_px_09_below" content_type="model/stl" file="assets/case_end_px_09_below.stl"/>
    <mesh name="case_end_px_09_between" content_type="model/stl" file="assets/case_end_px_09_between.stl"/>
    <mesh name="case_end_px_09_above" content_type="model/stl" file="assets/case_end_px_09_above.stl"/>
    <mesh name="case_end_px_10_below" content_type="model/stl" file="assets/case_end_px_10_below.stl"/>
    <mesh name="case_end_px_10_between" content_type="model/stl" file="assets/case_end_px_10_between.stl"/>
    <mesh name="case_end_px_10_above" content_type="model/stl" file="assets/case_end_px_10_above.stl"/>
    <mesh name="case_end_px_11_below" content_type="model/stl" file="assets/case_end_px_11_below.stl"/>
    <mesh name="case_end_px_11_between" content_type="model/stl" file="assets/case_end_px_11_between.stl"/>
    <mesh name="case_end_px_11_above" content_type="model/stl" file="assets/case_end_px_11_above.stl"/>
    <mesh name="case_end_px_12_below" content_type="model/stl" file="assets/case_end_px_12_below.stl"/>
    <mesh name="case_end_px_12_between" content_type="model/stl" file="assets/case_end_px_12_between.stl"/>
    <mesh name="case_end_px_12_above" content_type="model/stl" file="assets/case_end_px_12_above.stl"/>
    <mesh name="case_end_px_13_below" content_type="model/stl" file="assets/case_end_px_13_below.stl"/>
    <mesh name="case_end_px_13_between" content_type="model/stl" file="assets/case_end_px_13_between.stl"/>
    <mesh name="case_end_px_13_above" content_type="model/stl" file="assets/case_end_px_13_above.stl"/>
    <mesh name="case_end_px_14_below" content_type="model/stl" file="assets/case_end_px_14_below.stl"/>
    <mesh name="case_end_px_14_between" content_type="model/stl" file="assets/case_end_px_14_between.stl"/>
    <mesh name="case_end_px_14_above" content_type="model/stl" file="assets/case_end_px_14_above.stl"/>
    <mesh name="case_end_px_15_below" content_type="model/stl" file="assets/case_end_px_15_below.stl"/>
    <mesh name="case_end_px_15_between" content_type="model/stl" file="assets/case_end_px_15_between.stl"/>
    <mesh name="case_end_px_15_above" content_type="model/stl" file="assets/case_end_px_15_above.stl"/>
    <mesh name="case_end_px_16_below" content_type="model/stl" file="assets/case_end_px_16_below.stl"/>
    <mesh name="case_end_px_16_between" content_type="model/stl" file="assets/case_end_px_16_between.stl"/>
    <mesh name="case_end_px_16_above" content_type="model/stl" file="assets/case_end_px_16_above.stl"/>
    <mesh name="case_end_px_17_below" content_type="model/stl" file="assets/case_end_px_17_below.stl"/>
    <mesh name="case_end_px_17_between" content_type="model/stl" file="assets/case_end_px_17_between.stl"/>
    <mesh name="case_end_px_17_above" content_type="model/stl" file="assets/case_end_px_17_above.stl"/>
    <mesh name="case_end_px_18_below" content_type="model/stl" file="assets/case_end_px_18_below.stl"/>
    <mesh name="case_end_px_18_between" content_type="model/stl" file="assets/case_end_px_18_between.stl"/>
    <mesh name="case_end_px_18_above" content_type="model/stl" file="assets/case_end_px_18_above.stl"/>
    <mesh name="case_end_px_19_below" content_type="model/stl" file="assets/case_end_px_19_below.stl"/>
    <mesh name="case_end_px_19_between" content_type="model/stl" file="assets/case_end_px_19_between.stl"/>
    <mesh name="case_end_px_19_above" content_type="model/stl" file="assets/case_end_px_19_above.stl"/>
    <mesh name="case_end_px_20_below" content_type="model/stl" file="assets/case_end_px_20_below.stl"/>
    <mesh name="case_end_px_20_between" content_type="model/stl" file="assets/case_end_px_20_between.stl"/>
    <mesh name="case_end_px_20_above" content_type="model/stl" file="assets/case_end_px_20_above.stl"/>
    <mesh name="case_end_px_21_below" content_type="model/stl" file="assets/case_end_px_21_below.stl"/>
    <mesh name="case_end_px_21_between" content_type="model/stl" file="assets/case_end_px_21_between.stl"/>
    <mesh name="case_end_px_21_above" content_type="model/stl" file="assets/case_end_px_21_above.stl"/>
    <mesh name="case_end_px_22_below" content_type="model/stl" file="assets/case_end_px_22_below.stl"/>
    <mesh name="case_end_px_22_between" content_type="model/stl" file="assets/case_end_px_22_between.stl"/>
    <mesh name="case_end_px_22_above" content_type="model/stl" file="assets/case_end_px_22_above.stl"/>
    <mesh name="case_end_px_23_below" content_type="model/stl" file="assets/case_end_px_23_below.stl"/>
    <mesh name="case_end_px_23_between" content_type="model/stl" file="assets/case_end_px_23_between.stl"/>
    <mesh name="case_end_px_23_above" content_type="model/stl" file="assets/case_end_px_23_above.stl"/>
    <mesh name="case_end_px_24_below" content_type="model/stl" file="assets/case_end_px_24_below.stl"/>
    <mesh name="case_end_px_24_between" content_type="model/stl" file="assets/case_end_px_24_between.stl"/>
    <mesh name="case_end_px_24_above" content_type="model/stl" file="assets/case_end_px_24_above.stl"/>
    <mesh name="case_end_px_25_below" content_type="model/stl" file="assets/case_end_px_25_below.stl"/>
    <mesh name="case_end_px_25_between" content_type="model/stl" file="assets/case_end_px_25_between.stl"/>
    <mesh name="case_end_px_25_above" content_type="model/stl" file="assets/case_end_px_25_above.stl"/>
    <mesh name="case_end_px_26_below" content_type="model/stl" file="assets/case_end_px_26_below.stl"/>
    <mesh name="case_end_px_26_between" content_type="model/stl" file="assets/case_end_px_26_between.stl"/>
    <mesh name="case_end_px_26_above" content_type="model/stl" file="assets/case_end_px_26_above.stl"/>
    <mesh name="case_end_px_27_below" content_type="model/stl" file="assets/case_end_px_27_below.stl"/>
    <mesh name="case_end_px_27_between" content_type="model/stl" file="assets/case_end_px_27_between.stl"/>
    <mesh name="case_end_px_27_above" content_type="model/stl" file="assets/case_end_px_27_above.stl"/>
    <mesh name="case_end_px_28_below" content_type="model/stl" file="assets/case_end_px_28_below.stl"/>
    <mesh name="case_end_px_28_between" content_type="model/stl" file="assets/case_end_px_28_between.stl"/>
    <mesh name="case_end_px_28_above" content_type="model/stl" file="assets/case_end_px_28_above.stl"/>
    <mesh name="case_end_px_29_below" content_type="model/stl" file="assets/case_end_px_29_below.stl"/>
    <mesh name="case_end_px_29_between" content_type="model/stl" file="assets/case_end_px_29_between.stl"/>
    <mesh name="case_end_px_29_above" content_type="model/stl" file="assets/case_end_px_29_above.stl"/>
    <mesh name="case_end_px_30_below" content_type="model/stl" file="assets/case_end_px_30_below.stl"/>
    <mesh name="case_end_px_30_between" content_type="model/stl" file="assets/case_end_px_30_between.stl"/>
    <mesh name="case_end_px_30_above" content_type="model/stl" file="assets/case_end_px_30_above.stl"/>
    <mesh name="case_end_nx_00_below" content_type="model/stl" file="assets/case_end_nx_00_below.stl"/>
    <mesh name="case_end_nx_00_between" content_type="model/stl" file="assets/case_end_nx_00_between.stl"/>
    <mesh name="case_end_nx_00_above" content_type="model/stl" file="assets/case_end_nx_00_above.stl"/>
    <mesh name="case_end_nx_01_below" content_type="model/stl" file="assets/case_end_nx_01_below.stl"/>
    <mesh name="case_end_nx_01_between" content_type="model/stl" file="assets/case_end_nx_01_between.stl"/>
    <mesh name="case_end_nx_01_above" content_type="model/stl" file="assets/case_end_nx_01_above.stl"/>
    <mesh name="case_end_nx_02_below" content_type="model/stl" file="assets/case_end_nx_02_below.stl"/>
    <mesh name="case_end_nx_02_between" content_type="model/stl" file="assets/case_end_nx_02_between.stl"/>
    <mesh name="case_end_nx_02_above" content_type="model/stl" file="assets/case_end_nx_02_above.stl"/>
    <mesh name="case_end_nx_03_below" content_type="model/stl" file="assets/case_end_nx_03_below.stl"/>
    <mesh name="case_end_nx_03_between" content_type="model/stl" file="assets/case_end_nx_03_between.stl"/>
    <mesh name="case_end_nx_03_above" content_type="model/stl" file="assets/case_end_nx_03_above.stl"/>
    <mesh name="case_end_nx_04_below" content_type="model/stl" file="assets/case_end_nx_04_below.stl"/>
    <mesh name="case_end_nx_04_between" content_type="model/stl" file="assets/case_end_nx_04_between.stl"/>
    <mesh name="case_end_nx_04_above" content_type="model/stl" file="assets/case_end_nx_04_above.stl"/>
    <mesh name="case_end_nx_05_below" content_type="model/stl" file="assets/case_end_nx_05_below.stl"/>
    <mesh name="case_end_nx_05_between" content_type="model/stl" file="assets/case_end_nx_05_between.stl"/>
    <mesh name="case_end_nx_05_above" content_type="model/stl" file="assets/case_end_nx_05_above.stl"/>
    <mesh name="case_end_nx_06_below" content_type="model/stl" file="assets/case_end_nx_06_below.stl"/>
    <mesh name="case_end_nx_06_between" content_type="model/stl" file="assets/case_end_nx_06_between.stl"/>
    <mesh name="case_end_nx_06_above" content_type="model/stl" file="assets/case_end_nx_06_above.stl"/>
    <mesh name="case_end_nx_07_below" content_type="model/stl" file="assets/case_end_nx_07_below.stl"/>
    <mesh name="case_end_nx_07_between" content_type="model/stl" file="assets/case_end_nx_07_between.stl"/>
    <mesh name="case_end_nx_07_above" content_type="model/stl" file="assets/case_end_nx_07_above.stl"/>
    <mesh name="case_end_nx_08_below" content_type="model/stl" file="assets/case_end_nx_08_below.stl"/>
    <mesh name="case_end_nx_08_between" content_type="model/stl" file="assets/case_end_nx_08_between.stl"/>
    <mesh name="case_end_nx_08_above" content_type="model/stl" file="assets/case_end_nx_08_above.stl"/>
    <mesh name="case_end_nx_09_below" content_type="model/stl" file="assets/case_end_nx_09_below.stl"/>
    <mesh name="case_end_nx_09_between" content_type="model/stl" file="assets/case_end_nx_09_between.stl"/>
    <mesh name="case_end_nx_09_above" content_type="model/stl" file="assets/case_end_nx_09_above.stl"/>
    <mesh name="case_end_nx_10_below" content_type="model/stl" file="assets/case_end_nx_10_below.stl"/>
    <mesh name="case_end_nx_10_between" content_type="model/stl" file="assets/case_end_nx_10_between.stl"/>
    <mesh name="case_end_nx_10_above" content_type="model/stl" file="assets/case_end_nx_10_above.stl"/>
    <mesh name="case_end_nx_11_below" content_type="model/stl" file="assets/case_end_nx_11_below.stl"/>
    <mesh name="case_end_nx_11_between" content_type="model/stl" file="assets/case_end_nx_11_between.stl"/>
    <mesh name="case_end_nx_11_above" content_type="model/stl" file="assets/case_end_nx_11_above.stl"/>
    <mesh name="case_end_nx_12_below" content_type="model/stl" file="assets/case_end_nx_12_below.stl"/>
    <mesh name="case_end_nx_12_between" content_type="model/stl" file="assets/case_end_nx_12_between.stl"/>
    <mesh name="case_end_nx_12_above" content_type="model/stl" file="assets/case_end_nx_12_above.stl"/>
    <mesh name="case_end_nx_13_below" content_type="model/stl" file="assets/case_end_nx_13_below.stl"/>
    <mesh name="case_end_nx_13_between" content_type="model/stl" file="assets/case_end_nx_13_between.stl"/>
    <mesh name="case_end_nx_13_above" content_type="model/stl" file="assets/case_end_nx_13_above.stl"/>
    <mesh name="case_end_nx_14_below" content_type="model/stl" file="assets/case_end_nx_14_below.stl"/>
    <mesh name="case_end_nx_14_between" content_type="model/stl" file="assets/case_end_nx_14_between.stl"/>
    <mesh name="case_end_nx_14_above" content_type="model/stl" file="assets/case_end_nx_14_above.stl"/>
    <mesh name="case_end_nx_15_below" content_type="model/stl" file="assets/case_end_nx_15_below.stl"/>
    <mesh name="case_end_nx_15_between" content_type="model/stl" file="assets/case_end_nx_15_between.stl"/>
    <mesh name="case_end_nx_15_above" content_type="model/stl" file="assets/case_end_nx_15_above.stl"/>
    <mesh name="case_end_nx_16_below" content_type="model/stl" file="assets/case_end_nx_16_below.stl"/>
    <mesh name="case_end_nx_16_between" content_type="model/stl" file="assets/case_end_nx_16_between.stl"/>
    <mesh name="case_end_nx_16_above" content_type="model/stl" file="assets/case_end_nx_16_above.stl"/>
    <mesh name="case_end_nx_17_below" content_type="model/stl" file="assets/case_end_nx_17_below.stl"/>
    <mesh name="case_end_nx_17_between" content_type="model/stl" file="assets/case_end_nx_17_between.stl"/>
    <mesh name="case_end_nx_17_above" content_type="model/stl" file="assets/case_end_nx_17_above.stl"/>
    <mesh name="case_end_nx_18_below" content_type="model/stl" file="assets/case_end_nx_18_below.stl"/>
    <mesh name="case_end_nx_18_between" content_type="model/stl" file="assets/case_end_nx_18_between.stl"/>
    <mesh name="case_end_nx_18_above" content_type="model/stl" file="assets/case_end_nx_18_above.stl"/>
    <mesh name="case_end_nx_19_below" content_type="model/stl" file="assets/case_end_nx_19_below.stl"/>
    <mesh name="case_end_nx_19_between" content_type="model/stl" file="assets/case_end_nx_19_between.stl"/>
    <mesh name="case_end_nx_19_above" content_type="model/stl" file="assets/case_end_nx_19_above.stl"/>
    <mesh name="case_end_nx_20_below" content_type="model/stl" file="assets/case_end_nx_20_below.stl"/>
    <mesh name="case_end_nx_20_between" content_type="model/stl" file="assets/case_end_nx_20_between.stl"/>
    <mesh name="case_end_nx_20_above" content_type="model/stl" file="assets/case_end_nx_20_above.stl"/>
    <mesh name="case_end_nx_21_below" content_type="model/stl" file="assets/case_end_nx_21_below.stl"/>
    <mesh name="case_end_nx_21_between" content_type="model/stl" file="assets/case_end_nx_21_between.stl"/>
    <mesh name="case_end_nx_21_above" content_type="model/stl" file="assets/case_end_nx_21_above.stl"/>
    <mesh name="case_end_nx_22_below" content_type="model/stl" file="assets/case_end_nx_22_below.stl"/>
    <mesh name="case_end_nx_22_between" content_type="model/stl" file="assets/case_end_nx_22_between.stl"/>
    <mesh name="case_end_nx_22_above" content_type="model/stl" file="assets/case_end_nx_22_above.stl"/>
    <mesh name="case_end_nx_23_below" content_type="model/stl" file="assets/case_end_nx_23_below.stl"/>
    <mesh name="case_end_nx_23_between" content_type="model/stl" file="assets/case_end_nx_23_between.stl"/>
    <mesh name="case_end_nx_23_above" content_type="model/stl" file="assets/case_end_nx_23_above.stl"/>
    <mesh name="case_end_nx_24_below" content_type="model/stl" file="assets/case_end_nx_24_below.stl"/>
    <mesh name="case_end_nx_24_between" content_type="model/stl" file="assets/case_end_nx_24_between.stl"/>
    <mesh name="case_end_nx_24_above" content_type="model/stl" file="assets/case_end_nx_24_above.stl"/>
    <mesh name="case_end_nx_25_below" content_type="model/stl" file="assets/case_end_nx_25_below.stl"/>
    <mesh name="case_end_nx_25_between" content_type="model/stl" file="assets/case_end_nx_25_between.stl"/>
    <mesh name="case_end_nx_25_above" content_type="model/stl" file="assets/case_end_nx_25_above.stl"/>
    <mesh name="case_end_nx_26_below" content_type="model/stl" file="assets/case_end_nx_26_below.stl"/>
    <mesh name="case_end_nx_26_between" content_type="model/stl" file="assets/case_end_nx_26_between.stl"/>
    <mesh name="case_end_nx_26_above" content_type="model/stl" file="assets/case_end_nx_26_above.stl"/>
    <mesh name="case_end_nx_27_below" content_type="model/stl" file="assets/case_end_nx_27_below.stl"/>
    <mesh name="case_end_nx_27_between" content_type="model/stl" file="assets/case_end_nx_27_between.stl"/>
    <mesh name="case_end_nx_27_above" content_type="model/stl" file="assets/case_end_nx_27_above.stl"/>
    <mesh name="case_end_nx_28_below" content_type="model/stl" file="assets/case_end_nx_28_below.stl"/>
    <mesh name="case_end_nx_28_between" content_type="model/stl" file="assets/case_end_nx_28_between.stl"/>
    <mesh name="case_end_nx_28_above" content_type="model/stl" file="assets/case_end_nx_28_above.stl"/>
    <mesh name="case_end_nx_29_below" content_type="model/stl" file="assets/case_end_nx_29_below.stl"/>
    <mesh name="case_end_nx_29_between" content_type="model/stl" file="assets/case_end_nx_29_between.stl"/>
    <mesh name="case_end_nx_29_above" content_type="model/stl" file="assets/case_end_nx_29_above.stl"/>
    <mesh name="case_end_nx_30_below" content_type="model/stl" file="assets/case_end_nx_30_below.stl"/>
    <mesh name="case_end_nx_30_between" content_type="model/stl" file="assets/case_end_nx_30_between.stl"/>
    <mesh name="case_end_nx_30_above" content_type="model/stl" file="assets/case_end_nx_30_above.stl"/>
    <mesh name="mainshaft_visual" content_type="model/stl" file="assets/mainshaft_visual.stl"/>
    <mesh name="mainshaft_core" content_type="model/stl" file="assets/mainshaft_core.stl"/>
    <mesh name="mainshaft_synchro_34_front" content_type="model/stl" file="assets/mainshaft_synchro_34_front.stl"/>
    <mesh name="mainshaft_collar_34" content_type="model/stl" file="assets/mainshaft_collar_34.stl"/>
    <mesh name="mainshaft_synchro_34_rear" content_type="model/stl" file="assets/mainshaft_synchro_34_rear.stl"/>
    <mesh name="mainshaft_gear_3rd" content_type="model/stl" file="assets/mainshaft_gear_3rd.stl"/>
    <mesh name="mainshaft_gear_2nd" content_type="model/stl" file="assets/mainshaft_gear_2nd.stl"/>
    <mesh name="mainshaft_synchro_12_front" content_type="model/stl" file="assets/mainshaft_synchro_12_front.stl"/>
    <mesh name="mainshaft_gear_reverse" content_type="model/stl" file="assets/mainshaft_gear_reverse.stl"/>
    <mesh name="mainshaft_collar_12" content_type="model/stl" file="assets/mainshaft_collar_12.stl"/>
    <mesh name="mainshaft_synchro_12_rear" content_type="model/stl" file="assets/mainshaft_synchro_12_rear.stl"/>
    <mesh name="mainshaft_gear_1st" content_type="model/stl" file="assets/mainshaft_gear_1st.stl"/>
  </asset>

  <worldbody>
    <body name="countershaft" pos="0 0 0.1125" quat="0 -0.707107 0 0.707107">
      <geom name="countershaft_visual" class="sm465_visual" type="mesh" material="countershaft" mesh="countershaft_visual"/>
      <geom name="countershaft_core" class="sm465_collision" type="mesh" mesh="countershaft_core"/>
      <geom name="countershaft_counter_1st" class="sm465_collision" pos="0 0 -0.1145" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_1st"/>
      <geom name="countershaft_counter_reverse" class="sm465_collision" pos="0 0 -0.0515" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_reverse"/>
      <geom name="countershaft_counter_2nd" class="sm465_collision" pos="0 0 -0.0185" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_2nd"/>
      <geom name="countershaft_counter_3rd" class="sm465_collision" pos="0 0 0.0065" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_3rd"/>
      <geom name="countershaft_counter_drive" class="sm465_collision" pos="0 0 0.1225" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_drive"/>
    </body>
    <body name="case">
      <geom name="case_visual" class="sm465_visual" pos="0 0 0.15" quat="1 0 0 0" type="mesh" material="case" mesh="case_visual"/>
      <geom name="case_base" class="sm465_collision" size="0.14 0.105 0.0125" type="box"/>
      <geom name="case_end_px_ny" class="sm465_collision" size="0.0125 0.0325241 0.1625" pos="0.1525 -0.0724759 0.15" type="box"/>
      <geom name="case_end_px_py" class="sm465_collision" size="0.0125 0.0325241 0.1625" pos="0.1525 0.0724759 0.15" type="box"/>
      <geom name="case_end_px_00_below" class="sm465_collision" pos="0.1525 -0.0398 0.049" quat="1 0 0 0" type="mesh" mesh="case_end_px_00_below"/>
      <geom name="case_end_px_00_between" class="sm465_collision" pos="0.1525 -0.0398 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_00_between"/>
      <geom name="case_end_px_00_above" class="sm465_collision" pos="0.1525 -0.0398 0.271" quat="1 0 0 0" type="mesh" mesh="case_end_px_00_above"/>
      <geom name="case_end_px_01_below" class="sm465_collision" pos="0.1525 -0.0392 0.0471" quat="1 0 0 0" type="mesh" mesh="case_end_px_01_below"/>
      <geom name="case_end_px_01_between" class="sm465_collision" pos="0.1525 -0.0392 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_01_between"/>
      <geom name="case_end_px_01_above" class="sm465_collision" pos="0.1525 -0.0392 0.2729" quat="1 0 0 0" type="mesh" mesh="case_end_px_01_above"/>
      <geom name="case_end_px_02_below" class="sm465_collision" pos="0.1525 -0.0382 0.0451" quat="1 0 0 0" type="mesh" mesh="case_end_px_02_below"/>
      <geom name="case_end_px_02_between" class="sm465_collision" pos="0.1525 -0.0382 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_02_between"/>
      <geom name="case_end_px_02_above" class="sm465_collision" pos="0.1525 -0.0382 0.2749" quat="1 0 0 0" type="mesh" mesh="case_end_px_02_above"/>
      <geom name="case_end_px_03_below" class="sm465_collision" pos="0.1525 -0.0369 0.0433" quat="1 0 0 0" type="mesh" mesh="case_end_px_03_below"/>
      <geom name="case_end_px_03_between" class="sm465_collision" pos="0.1525 -0.0369 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_03_between"/>
      <geom name="case_end_px_03_above" class="sm465_collision" pos="0.1525 -0.0369 0.2767" quat="1 0 0 0" type="mesh" mesh="case_end_px_03_above"/>
      <geom name="case_end_px_04_below" class="sm465_collision" pos="0.1525 -0.0352 0.0414" quat="1 0 0 0" type="mesh" mesh="case_end_px_04_below"/>
      <geom name="case_end_px_04_between" class="sm465_collision" pos="0.1525 -0.0352 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_04_between"/>
      <geom name="case_end_px_04_above" class="sm465_collision" pos="0.1525 -0.0352 0.2786" quat="1 0 0 0" type="mesh" mesh="case_end_px_04_above"/>
      <geom name="case_end_px_05_below" class="sm465_collision" pos="0.1525 -0.0332 0.0397" quat="1 0 0 0" type="mesh" mesh="case_end_px_05_below"/>
      <geom name="case_end_px_05_between" class="sm465_collision" pos="0.1525 -0.0332 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_05_between"/>
      <geom name="case_end_px_05_above" class="sm465_collision" pos="0.1525 -0.0332 0.2803" quat="1 0 0 0" type="mesh" mesh="case_end_px_05_above"/>
      <geom name="case_end_px_06_below" class="sm465_collision" pos="0.1525 -0.0309 0.0381" quat="1 0 0 0" type="mesh" mesh="case_end_px_06_below"/>
      <geom name="case_end_px_06_between" class="sm465_collision" pos="0.1525 -0.0309 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_06_between"/>
      <geom name="case_end_px_06_above" class="sm465_collision" pos="0.1525 -0.0309 0.2819" quat="1 0 0 0" type="mesh" mesh="case_end_px_06_above"/>
      <geom name="case_end_px_07_below" class="sm465_collision" pos="0.1525 -0.0283 0.0366" quat="1 0 0 0" type="mesh" mesh="case_end_px_07_below"/>
      <geom name="case_end_px_07_between" class="sm465_collision" pos="0.1525 -0.0283 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_07_between"/>
      <geom name="case_end_px_07_above" class="sm465_collision" pos="0.1525 -0.0283 0.2834" quat="1 0 0 0" type="mesh" mesh="case_end_px_07_above"/>
      <geom name="case_end_px_08_below" class="sm465_collision" pos="0.1525 -0.0253 0.0352" quat="1 0 0 0" type="mesh" mesh="case_end_px_08_below"/>
      <geom name="case_end_px_08_between" class="sm465_collision" pos="0.1525 -0.0253 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_08_between"/>
      <geom name="case_end_px_08_above" class="sm465_collision" pos="0.1525 -0.0253 0.2848" quat="1 0 0 0" type="mesh" mesh="case_end_px_08_above"/>
      <geom name="case_end_px_09_below" class="sm465_collision" pos="0.1525 -0.0222 0.0339" quat="1 0 0 0" type="mesh" mesh="case_end_px_09_below"/>
      <geom name="case_end_px_09_between" class="sm465_collision" pos="0.1525 -0.0222 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_09_between"/>
      <geom name="case_end_px_09_above" class="sm465_collision" pos="0.1525 -0.0222 0.2861" quat="1 0 0 0" type="mesh" mesh="case_end_px_09_above"/>
      <geom name="case_end_px_10_below" class="sm465_collision" pos="0.1525 -0.0188 0.0328" quat="1 0 0 0" type="mesh" mesh="case_end_px_10_below"/>
      <geom name="case_end_px_10_between" class="sm465_collision" pos="0.1525 -0.0188 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_10_between"/>
      <geom name="case_end_px_10_above" class="sm465_collision" pos="0.1525 -0.0188 0.2872" quat="1 0 0 0" type="mesh" mesh="case_end_px_10_above"/>
      <geom name="case_end_px_11_below" class="sm465_collision" pos="0.1525 -0.0153 0.0319" quat="1 0 0 0" type="mesh" mesh="case_end_px_11_below"/>
      <geom name="case_end_px_11_between" class="sm465_collision" pos="0.1525 -0.0153 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_11_between"/>
      <geom name="case_end_px_11_above" class="sm465_collision" pos="0.1525 -0.0153 0.2881" quat="1 0 0 0" type="mesh" mesh="case_end_px_11_above"/>
      <geom name="case_end_px_12_below" class="sm465_collision" pos="0.1525 -0.0116 0.0312" quat="1 0 0 0" type="mesh" mesh="case_end_px_12_below"/>
      <geom name="case_end_px_12_between" class="sm465_collision" pos="0.1525 -0.0116 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_12_between"/>
      <geom name="case_end_px_12_above" class="sm465_collision" pos="0.1525 -0.0116 0.2888" quat="1 0 0 0" type="mesh" mesh="case_end_px_12_above"/>
      <geom name="case_end_px_13_below" class="sm465_collision" pos="0.1525 -0.0078 0.0306" quat="1 0 0 0" type="mesh" mesh="case_end_px_13_below"/>
      <geom name="case_end_px_13_between" class="sm465_collision" pos="0.1525 -0.0078 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_13_between"/>
      <geom name="case_end_px_13_above" class="sm465_collision" pos="0.1525 -0.0078 0.2894" quat="1 0 0 0" type="mesh" mesh="case_end_px_13_above"/>
      <geom name="case_end_px_14_below" class="sm465_collision" pos="0.1525 -0.0039 0.0302" quat="1 0 0 0" type="mesh" mesh="case_end_px_14_below"/>
      <geom name="case_end_px_14_between" class="sm465_collision" pos="0.1525 -0.0039 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_14_between"/>
      <geom name="case_end_px_14_above" class="sm465_collision" pos="0.1525 -0.0039 0.2898" quat="1 0 0 0" type="mesh" mesh="case_end_px_14_above"/>
      <geom name="case_end_px_15_below" class="sm465_collision" pos="0.1525 0 0.03" quat="1 0 0 0" type="mesh" mesh="case_end_px_15_below"/>
      <geom name="case_end_px_15_between" class="sm465_collision" pos="0.1525 0 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_15_between"/>
      <geom name="case_end_px_15_above" class="sm465_collision" pos="0.1525 0 0.29" quat="1 0 0 0" type="mesh" mesh="case_end_px_15_above"/>
      <geom name="case_end_px_16_below" class="sm465_collision" pos="0.1525 0.0039 0.0302" quat="1 0 0 0" type="mesh" mesh="case_end_px_16_below"/>
      <geom name="case_end_px_16_between" class="sm465_collision" pos="0.1525 0.0039 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_16_between"/>
      <geom name="case_end_px_16_above" class="sm465_collision" pos="0.1525 0.0039 0.2898" quat="1 0 0 0" type="mesh" mesh="case_end_px_16_above"/>
      <geom name="case_end_px_17_below" class="sm465_collision" pos="0.1525 0.0078 0.0306" quat="1 0 0 0" type="mesh" mesh="case_end_px_17_below"/>
      <geom name="case_end_px_17_between" class="sm465_collision" pos="0.1525 0.0078 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_17_between"/>
      <geom name="case_end_px_17_above" class="sm465_collision" pos="0.1525 0.0078 0.2894" quat="1 0 0 0" type="mesh" mesh="case_end_px_17_above"/>
      <geom name="case_end_px_18_below" class="sm465_collision" pos="0.1525 0.0116 0.0312" quat="1 0 0 0" type="mesh" mesh="case_end_px_18_below"/>
      <geom name="case_end_px_18_between" class="sm465_collision" pos="0.1525 0.0116 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_18_between"/>
      <geom name="case_end_px_18_above" class="sm465_collision" pos="0.1525 0.0116 0.2888" quat="1 0 0 0" type="mesh" mesh="case_end_px_18_above"/>
      <geom name="case_end_px_19_below" class="sm465_collision" pos="0.1525 0.0153 0.0319" quat="1 0 0 0" type="mesh" mesh="case_end_px_19_below"/>
      <geom name="case_end_px_19_between" class="sm465_collision" pos="0.1525 0.0153 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_19_between"/>
      <geom name="case_end_px_19_above" class="sm465_collision" pos="0.1525 0.0153 0.2881" quat="1 0 0 0" type="mesh" mesh="case_end_px_19_above"/>
      <geom name="case_end_px_20_below" class="sm465_collision" pos="0.1525 0.0188 0.0328" quat="1 0 0 0" type="mesh" mesh="case_end_px_20_below"/>
      <geom name="case_end_px_20_between" class="sm465_collision" pos="0.1525 0.0188 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_20_between"/>
      <geom name="case_end_px_20_above" class="sm465_collision" pos="0.1525 0.0188 0.2872" quat="1 0 0 0" type="mesh" mesh="case_end_px_20_above"/>
      <geom name="case_end_px_21_below" class="sm465_collision" pos="0.1525 0.0222 0.0339" quat="1 0 0 0" type="mesh" mesh="case_end_px_21_below"/>
      <geom name="case_end_px_21_between" class="sm465_collision" pos="0.1525 0.0222 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_21_between"/>
      <geom name="case_end_px_21_above" class="sm465_collision" pos="0.1525 0.0222 0.2861" quat="1 0 0 0" type="mesh" mesh="case_end_px_21_above"/>
      <geom name="case_end_px_22_below" class="sm465_collision" pos="0.1525 0.0253 0.0352" quat="1 0 0 0" type="mesh" mesh="case_end_px_22_below"/>
      <geom name="case_end_px_22_between" class="sm465_collision" pos="0.1525 0.0253 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_22_between"/>
      <geom name="case_end_px_22_above" class="sm465_collision" pos="0.1525 0.0253 0.2848" quat="1 0 0 0" type="mesh" mesh="case_end_px_22_above"/>
      <geom name="case_end_px_23_below" class="sm465_collision" pos="0.1525 0.0283 0.0366" quat="1 0 0 0" type="mesh" mesh="case_end_px_23_below"/>
      <geom name="case_end_px_23_between" class="sm465_collision" pos="0.1525 0.0283 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_23_between"/>
      <geom name="case_end_px_23_above" class="sm465_collision" pos="0.1525 0.0283 0.2834" quat="1 0 0 0" type="mesh" mesh="case_end_px_23_above"/>
      <geom name="case_end_px_24_below" class="sm465_collision" pos="0.1525 0.0309 0.0381" quat="1 0 0 0" type="mesh" mesh="case_end_px_24_below"/>
      <geom name="case_end_px_24_between" class="sm465_collision" pos="0.1525 0.0309 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_24_between"/>
      <geom name="case_end_px_24_above" class="sm465_collision" pos="0.1525 0.0309 0.2819" quat="1 0 0 0" type="mesh" mesh="case_end_px_24_above"/>
      <geom name="case_end_px_25_below" class="sm465_collision" pos="0.1525 0.0332 0.0397" quat="1 0 0 0" type="mesh" mesh="case_end_px_25_below"/>
      <geom name="case_end_px_25_between" class="sm465_collision" pos="0.1525 0.0332 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_25_between"/>
      <geom name="case_end_px_25_above" class="sm465_collision" pos="0.1525 0.0332 0.2803" quat="1 0 0 0" type="mesh" mesh="case_end_px_25_above"/>
      <geom name="case_end_px_26_below" class="sm465_collision" pos="0.1525 0.0352 0.0414" quat="1 0 0 0" type="mesh" mesh="case_end_px_26_below"/>
      <geom name="case_end_px_26_between" class="sm465_collision" pos="0.1525 0.0352 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_26_between"/>
      <geom name="case_end_px_26_above" class="sm465_collision" pos="0.1525 0.0352 0.2786" quat="1 0 0 0" type="mesh" mesh="case_end_px_26_above"/>
      <geom name="case_end_px_27_below" class="sm465_collision" pos="0.1525 0.0369 0.0433" quat="1 0 0 0" type="mesh" mesh="case_end_px_27_below"/>
      <geom name="case_end_px_27_between" class="sm465_collision" pos="0.1525 0.0369 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_27_between"/>
      <geom name="case_end_px_27_above" class="sm465_collision" pos="0.1525 0.0369 0.2767" quat="1 0 0 0" type="mesh" mesh="case_end_px_27_above"/>
      <geom name="case_end_px_28_below" class="sm465_collision" pos="0.1525 0.0382 0.0451" quat="1 0 0 0" type="mesh" mesh="case_end_px_28_below"/>
      <geom name="case_end_px_28_between" class="sm465_collision" pos="0.1525 0.0382 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_28_between"/>
      <geom name="case_end_px_28_above" class="sm465_collision" pos="0.1525 0.0382 0.2749" quat="1 0 0 0" type="mesh" mesh="case_end_px_28_above"/>
      <geom name="case_end_px_29_below" class="sm465_collision" pos="0.1525 0.0392 0.0471" quat="1 0 0 0" type="mesh" mesh="case_end_px_29_below"/>
      <geom name="case_end_px_29_between" class="sm465_collision" pos="0.1525 0.0392 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_29_between"/>
      <geom name="case_end_px_29_above" class="sm465_collision" pos="0.1525 0.0392 0.2729" quat="1 0 0 0" type="mesh" mesh="case_end_px_29_above"/>
      <geom name="case_end_px_30_below" class="sm465_collision" pos="0.1525 0.0398 0.049" quat="1 0 0 0" type="mesh" mesh="case_end_px_30_below"/>
      <geom name="case_end_px_30_between" class="sm465_collision" pos="0.1525 0.0398 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_px_30_between"/>
      <geom name="case_end_px_30_above" class="sm465_collision" pos="0.1525 0.0398 0.271" quat="1 0 0 0" type="mesh" mesh="case_end_px_30_above"/>
      <geom name="case_end_nx_ny" class="sm465_collision" size="0.0125 0.0325241 0.1625" pos="-0.1525 -0.0724759 0.15" type="box"/>
      <geom name="case_end_nx_py" class="sm465_collision" size="0.0125 0.0325241 0.1625" pos="-0.1525 0.0724759 0.15" type="box"/>
      <geom name="case_end_nx_00_below" class="sm465_collision" pos="-0.1525 -0.0398 0.049" quat="1 0 0 0" type="mesh" mesh="case_end_nx_00_below"/>
      <geom name="case_end_nx_00_between" class="sm465_collision" pos="-0.1525 -0.0398 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_00_between"/>
      <geom name="case_end_nx_00_above" class="sm465_collision" pos="-0.1525 -0.0398 0.271" quat="1 0 0 0" type="mesh" mesh="case_end_nx_00_above"/>
      <geom name="case_end_nx_01_below" class="sm465_collision" pos="-0.1525 -0.0392 0.0471" quat="1 0 0 0" type="mesh" mesh="case_end_nx_01_below"/>
      <geom name="case_end_nx_01_between" class="sm465_collision" pos="-0.1525 -0.0392 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_01_between"/>
      <geom name="case_end_nx_01_above" class="sm465_collision" pos="-0.1525 -0.0392 0.2729" quat="1 0 0 0" type="mesh" mesh="case_end_nx_01_above"/>
      <geom name="case_end_nx_02_below" class="sm465_collision" pos="-0.1525 -0.0382 0.0451" quat="1 0 0 0" type="mesh" mesh="case_end_nx_02_below"/>
      <geom name="case_end_nx_02_between" class="sm465_collision" pos="-0.1525 -0.0382 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_02_between"/>
      <geom name="case_end_nx_02_above" class="sm465_collision" pos="-0.1525 -0.0382 0.2749" quat="1 0 0 0" type="mesh" mesh="case_end_nx_02_above"/>
      <geom name="case_end_nx_03_below" class="sm465_collision" pos="-0.1525 -0.0369 0.0433" quat="1 0 0 0" type="mesh" mesh="case_end_nx_03_below"/>
      <geom name="case_end_nx_03_between" class="sm465_collision" pos="-0.1525 -0.0369 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_03_between"/>
      <geom name="case_end_nx_03_above" class="sm465_collision" pos="-0.1525 -0.0369 0.2767" quat="1 0 0 0" type="mesh" mesh="case_end_nx_03_above"/>
      <geom name="case_end_nx_04_below" class="sm465_collision" pos="-0.1525 -0.0352 0.0414" quat="1 0 0 0" type="mesh" mesh="case_end_nx_04_below"/>
      <geom name="case_end_nx_04_between" class="sm465_collision" pos="-0.1525 -0.0352 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_04_between"/>
      <geom name="case_end_nx_04_above" class="sm465_collision" pos="-0.1525 -0.0352 0.2786" quat="1 0 0 0" type="mesh" mesh="case_end_nx_04_above"/>
      <geom name="case_end_nx_05_below" class="sm465_collision" pos="-0.1525 -0.0332 0.0397" quat="1 0 0 0" type="mesh" mesh="case_end_nx_05_below"/>
      <geom name="case_end_nx_05_between" class="sm465_collision" pos="-0.1525 -0.0332 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_05_between"/>
      <geom name="case_end_nx_05_above" class="sm465_collision" pos="-0.1525 -0.0332 0.2803" quat="1 0 0 0" type="mesh" mesh="case_end_nx_05_above"/>
      <geom name="case_end_nx_06_below" class="sm465_collision" pos="-0.1525 -0.0309 0.0381" quat="1 0 0 0" type="mesh" mesh="case_end_nx_06_below"/>
      <geom name="case_end_nx_06_between" class="sm465_collision" pos="-0.1525 -0.0309 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_06_between"/>
      <geom name="case_end_nx_06_above" class="sm465_collision" pos="-0.1525 -0.0309 0.2819" quat="1 0 0 0" type="mesh" mesh="case_end_nx_06_above"/>
      <geom name="case_end_nx_07_below" class="sm465_collision" pos="-0.1525 -0.0283 0.0366" quat="1 0 0 0" type="mesh" mesh="case_end_nx_07_below"/>
      <geom name="case_end_nx_07_between" class="sm465_collision" pos="-0.1525 -0.0283 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_07_between"/>
      <geom name="case_end_nx_07_above" class="sm465_collision" pos="-0.1525 -0.0283 0.2834" quat="1 0 0 0" type="mesh" mesh="case_end_nx_07_above"/>
      <geom name="case_end_nx_08_below" class="sm465_collision" pos="-0.1525 -0.0253 0.0352" quat="1 0 0 0" type="mesh" mesh="case_end_nx_08_below"/>
      <geom name="case_end_nx_08_between" class="sm465_collision" pos="-0.1525 -0.0253 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_08_between"/>
      <geom name="case_end_nx_08_above" class="sm465_collision" pos="-0.1525 -0.0253 0.2848" quat="1 0 0 0" type="mesh" mesh="case_end_nx_08_above"/>
      <geom name="case_end_nx_09_below" class="sm465_collision" pos="-0.1525 -0.0222 0.0339" quat="1 0 0 0" type="mesh" mesh="case_end_nx_09_below"/>
      <geom name="case_end_nx_09_between" class="sm465_collision" pos="-0.1525 -0.0222 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_09_between"/>
      <geom name="case_end_nx_09_above" class="sm465_collision" pos="-0.1525 -0.0222 0.2861" quat="1 0 0 0" type="mesh" mesh="case_end_nx_09_above"/>
      <geom name="case_end_nx_10_below" class="sm465_collision" pos="-0.1525 -0.0188 0.0328" quat="1 0 0 0" type="mesh" mesh="case_end_nx_10_below"/>
      <geom name="case_end_nx_10_between" class="sm465_collision" pos="-0.1525 -0.0188 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_10_between"/>
      <geom name="case_end_nx_10_above" class="sm465_collision" pos="-0.1525 -0.0188 0.2872" quat="1 0 0 0" type="mesh" mesh="case_end_nx_10_above"/>
      <geom name="case_end_nx_11_below" class="sm465_collision" pos="-0.1525 -0.0153 0.0319" quat="1 0 0 0" type="mesh" mesh="case_end_nx_11_below"/>
      <geom name="case_end_nx_11_between" class="sm465_collision" pos="-0.1525 -0.0153 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_11_between"/>
      <geom name="case_end_nx_11_above" class="sm465_collision" pos="-0.1525 -0.0153 0.2881" quat="1 0 0 0" type="mesh" mesh="case_end_nx_11_above"/>
      <geom name="case_end_nx_12_below" class="sm465_collision" pos="-0.1525 -0.0116 0.0312" quat="1 0 0 0" type="mesh" mesh="case_end_nx_12_below"/>
      <geom name="case_end_nx_12_between" class="sm465_collision" pos="-0.1525 -0.0116 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_12_between"/>
      <geom name="case_end_nx_12_above" class="sm465_collision" pos="-0.1525 -0.0116 0.2888" quat="1 0 0 0" type="mesh" mesh="case_end_nx_12_above"/>
      <geom name="case_end_nx_13_below" class="sm465_collision" pos="-0.1525 -0.0078 0.0306" quat="1 0 0 0" type="mesh" mesh="case_end_nx_13_below"/>
      <geom name="case_end_nx_13_between" class="sm465_collision" pos="-0.1525 -0.0078 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_13_between"/>
      <geom name="case_end_nx_13_above" class="sm465_collision" pos="-0.1525 -0.0078 0.2894" quat="1 0 0 0" type="mesh" mesh="case_end_nx_13_above"/>
      <geom name="case_end_nx_14_below" class="sm465_collision" pos="-0.1525 -0.0039 0.0302" quat="1 0 0 0" type="mesh" mesh="case_end_nx_14_below"/>
      <geom name="case_end_nx_14_between" class="sm465_collision" pos="-0.1525 -0.0039 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_14_between"/>
      <geom name="case_end_nx_14_above" class="sm465_collision" pos="-0.1525 -0.0039 0.2898" quat="1 0 0 0" type="mesh" mesh="case_end_nx_14_above"/>
      <geom name="case_end_nx_15_below" class="sm465_collision" pos="-0.1525 0 0.03" quat="1 0 0 0" type="mesh" mesh="case_end_nx_15_below"/>
      <geom name="case_end_nx_15_between" class="sm465_collision" pos="-0.1525 0 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_15_between"/>
      <geom name="case_end_nx_15_above" class="sm465_collision" pos="-0.1525 0 0.29" quat="1 0 0 0" type="mesh" mesh="case_end_nx_15_above"/>
      <geom name="case_end_nx_16_below" class="sm465_collision" pos="-0.1525 0.0039 0.0302" quat="1 0 0 0" type="mesh" mesh="case_end_nx_16_below"/>
      <geom name="case_end_nx_16_between" class="sm465_collision" pos="-0.1525 0.0039 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_16_between"/>
      <geom name="case_end_nx_16_above" class="sm465_collision" pos="-0.1525 0.0039 0.2898" quat="1 0 0 0" type="mesh" mesh="case_end_nx_16_above"/>
      <geom name="case_end_nx_17_below" class="sm465_collision" pos="-0.1525 0.0078 0.0306" quat="1 0 0 0" type="mesh" mesh="case_end_nx_17_below"/>
      <geom name="case_end_nx_17_between" class="sm465_collision" pos="-0.1525 0.0078 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_17_between"/>
      <geom name="case_end_nx_17_above" class="sm465_collision" pos="-0.1525 0.0078 0.2894" quat="1 0 0 0" type="mesh" mesh="case_end_nx_17_above"/>
      <geom name="case_end_nx_18_below" class="sm465_collision" pos="-0.1525 0.0116 0.0312" quat="1 0 0 0" type="mesh" mesh="case_end_nx_18_below"/>
      <geom name="case_end_nx_18_between" class="sm465_collision" pos="-0.1525 0.0116 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_18_between"/>
      <geom name="case_end_nx_18_above" class="sm465_collision" pos="-0.1525 0.0116 0.2888" quat="1 0 0 0" type="mesh" mesh="case_end_nx_18_above"/>
      <geom name="case_end_nx_19_below" class="sm465_collision" pos="-0.1525 0.0153 0.0319" quat="1 0 0 0" type="mesh" mesh="case_end_nx_19_below"/>
      <geom name="case_end_nx_19_between" class="sm465_collision" pos="-0.1525 0.0153 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_19_between"/>
      <geom name="case_end_nx_19_above" class="sm465_collision" pos="-0.1525 0.0153 0.2881" quat="1 0 0 0" type="mesh" mesh="case_end_nx_19_above"/>
      <geom name="case_end_nx_20_below" class="sm465_collision" pos="-0.1525 0.0188 0.0328" quat="1 0 0 0" type="mesh" mesh="case_end_nx_20_below"/>
      <geom name="case_end_nx_20_between" class="sm465_collision" pos="-0.1525 0.0188 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_20_between"/>
      <geom name="case_end_nx_20_above" class="sm465_collision" pos="-0.1525 0.0188 0.2872" quat="1 0 0 0" type="mesh" mesh="case_end_nx_20_above"/>
      <geom name="case_end_nx_21_below" class="sm465_collision" pos="-0.1525 0.0222 0.0339" quat="1 0 0 0" type="mesh" mesh="case_end_nx_21_below"/>
      <geom name="case_end_nx_21_between" class="sm465_collision" pos="-0.1525 0.0222 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_21_between"/>
      <geom name="case_end_nx_21_above" class="sm465_collision" pos="-0.1525 0.0222 0.2861" quat="1 0 0 0" type="mesh" mesh="case_end_nx_21_above"/>
      <geom name="case_end_nx_22_below" class="sm465_collision" pos="-0.1525 0.0253 0.0352" quat="1 0 0 0" type="mesh" mesh="case_end_nx_22_below"/>
      <geom name="case_end_nx_22_between" class="sm465_collision" pos="-0.1525 0.0253 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_22_between"/>
      <geom name="case_end_nx_22_above" class="sm465_collision" pos="-0.1525 0.0253 0.2848" quat="1 0 0 0" type="mesh" mesh="case_end_nx_22_above"/>
      <geom name="case_end_nx_23_below" class="sm465_collision" pos="-0.1525 0.0283 0.0366" quat="1 0 0 0" type="mesh" mesh="case_end_nx_23_below"/>
      <geom name="case_end_nx_23_between" class="sm465_collision" pos="-0.1525 0.0283 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_23_between"/>
      <geom name="case_end_nx_23_above" class="sm465_collision" pos="-0.1525 0.0283 0.2834" quat="1 0 0 0" type="mesh" mesh="case_end_nx_23_above"/>
      <geom name="case_end_nx_24_below" class="sm465_collision" pos="-0.1525 0.0309 0.0381" quat="1 0 0 0" type="mesh" mesh="case_end_nx_24_below"/>
      <geom name="case_end_nx_24_between" class="sm465_collision" pos="-0.1525 0.0309 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_24_between"/>
      <geom name="case_end_nx_24_above" class="sm465_collision" pos="-0.1525 0.0309 0.2819" quat="1 0 0 0" type="mesh" mesh="case_end_nx_24_above"/>
      <geom name="case_end_nx_25_below" class="sm465_collision" pos="-0.1525 0.0332 0.0397" quat="1 0 0 0" type="mesh" mesh="case_end_nx_25_below"/>
      <geom name="case_end_nx_25_between" class="sm465_collision" pos="-0.1525 0.0332 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_25_between"/>
      <geom name="case_end_nx_25_above" class="sm465_collision" pos="-0.1525 0.0332 0.2803" quat="1 0 0 0" type="mesh" mesh="case_end_nx_25_above"/>
      <geom name="case_end_nx_26_below" class="sm465_collision" pos="-0.1525 0.0352 0.0414" quat="1 0 0 0" type="mesh" mesh="case_end_nx_26_below"/>
      <geom name="case_end_nx_26_between" class="sm465_collision" pos="-0.1525 0.0352 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_26_between"/>
      <geom name="case_end_nx_26_above" class="sm465_collision" pos="-0.1525 0.0352 0.2786" quat="1 0 0 0" type="mesh" mesh="case_end_nx_26_above"/>
      <geom name="case_end_nx_27_below" class="sm465_collision" pos="-0.1525 0.0369 0.0433" quat="1 0 0 0" type="mesh" mesh="case_end_nx_27_below"/>
      <geom name="case_end_nx_27_between" class="sm465_collision" pos="-0.1525 0.0369 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_27_between"/>
      <geom name="case_end_nx_27_above" class="sm465_collision" pos="-0.1525 0.0369 0.2767" quat="1 0 0 0" type="mesh" mesh="case_end_nx_27_above"/>
      <geom name="case_end_nx_28_below" class="sm465_collision" pos="-0.1525 0.0382 0.0451" quat="1 0 0 0" type="mesh" mesh="case_end_nx_28_below"/>
      <geom name="case_end_nx_28_between" class="sm465_collision" pos="-0.1525 0.0382 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_28_between"/>
      <geom name="case_end_nx_28_above" class="sm465_collision" pos="-0.1525 0.0382 0.2749" quat="1 0 0 0" type="mesh" mesh="case_end_nx_28_above"/>
      <geom name="case_end_nx_29_below" class="sm465_collision" pos="-0.1525 0.0392 0.0471" quat="1 0 0 0" type="mesh" mesh="case_end_nx_29_below"/>
      <geom name="case_end_nx_29_between" class="sm465_collision" pos="-0.1525 0.0392 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_29_between"/>
      <geom name="case_end_nx_29_above" class="sm465_collision" pos="-0.1525 0.0392 0.2729" quat="1 0 0 0" type="mesh" mesh="case_end_nx_29_above"/>
      <geom name="case_end_nx_30_below" class="sm465_collision" pos="-0.1525 0.0398 0.049" quat="1 0 0 0" type="mesh" mesh="case_end_nx_30_below"/>
      <geom name="case_end_nx_30_between" class="sm465_collision" pos="-0.1525 0.0398 0.17" quat="1 0 0 0" type="mesh" mesh="case_end_nx_30_between"/>
      <geom name="case_end_nx_30_above" class="sm465_collision" pos="-0.1525 0.0398 0.271" quat="1 0 0 0" type="mesh" mesh="case_end_nx_30_above"/>
      <geom name="case_side_ny_front" class="sm465_collision" size="0.0105 0.0125 0.15" pos="-0.1295 -0.0925 0.1625" type="box"/>
      <geom name="case_side_ny_rear" class="sm465_collision" size="0.0805 0.0125 0.15" pos="0.0595 -0.0925 0.1625" type="box"/>
      <geom name="case_side_ny_sill" class="sm465_collision" size="0.049 0.0125 0.01125" pos="-0.07 -0.0925 0.02375" type="box"/>
      <geom name="case_side_ny_lintel" class="sm465_collision" size="0.049 0.0125 0.07125" pos="-0.07 -0.0925 0.24125" type="box"/>
      <geom name="case_side_py_front" class="sm465_collision" size="0.0105 0.0125 0.15" pos="-0.1295 0.0925 0.1625" type="box"/>
      <geom name="case_side_py_rear" class="sm465_collision" size="0.0805 0.0125 0.15" pos="0.0595 0.0925 0.1625" type="box"/>
      <geom name="case_side_py_sill" class="sm465_collision" size="0.049 0.0125 0.01125" pos="-0.07 0.0925 0.02375" type="box"/>
      <geom name="case_side_py_lintel" class="sm465_collision" size="0.049 0.0125 0.07125" pos="-0.07 0.0925 0.24125" type="box"/>
    </body>
    <body name="mainshaft" pos="0.08 0 0.2375" quat="0.707107 0 0.707107 0">
      <inertial pos="0 0 -0.0334139" mass="14.0241" diaginertia="0.0713564 0.0713564 0.0193406"/>
      <joint name="mainshaft_free" type="free"/>
      <geom name="mainshaft_visual" class="sm465_visual" type="mesh" material="mainshaft" mesh="mainshaft_visual"/>
      <geom name="mainshaft_core" class="sm465_collision" type="mesh" mesh="mainshaft_core"/>
      <geom name="mainshaft_synchro_34_front" class="sm465_collision" pos="0 0 -0.141" quat="1 0 0 0" type="mesh" mesh="mainshaft_synchro_34_front"/>
      <geom name="mainshaft_collar_34" class="sm465_collision" pos="0 0 -0.122" quat="1 0 0 0" type="mesh" mesh="mainshaft_collar_34"/>
      <geom name="mainshaft_synchro_34_rear" class="sm465_collision" pos="0 0 -0.103" quat="1 0 0 0" type="mesh" mesh="mainshaft_synchro_34_rear"/>
      <geom name="mainshaft_gear_3rd" class="sm465_collision" pos="0 0 -0.0865" quat="1 0 0 0" type="mesh" mesh="mainshaft_gear_3rd"/>
      <geom name="mainshaft_gear_2nd" class="sm465_collision" pos="0 0 -0.0615" quat="1 0 0 0" type="mesh" mesh="mainshaft_gear_2nd"/>
      <geom name="mainshaft_synchro_12_front" class="sm465_collision" pos="0 0 -0.045" quat="1 0 0 0" type="mesh" mesh="mainshaft_synchro_12_front"/>
      <geom name="mainshaft_gear_reverse" class="sm465_collision" pos="0 0 -0.0285" quat="1 0 0 0" type="mesh" mesh="mainshaft_gear_reverse"/>
      <geom name="mainshaft_collar_12" class="sm465_collision" pos="0 0 -0.001" quat="1 0 0 0" type="mesh" mesh="mainshaft_collar_12"/>
      <geom name="mainshaft_synchro_12_rear" class="sm465_collision" pos="0 0 0.018" quat="1 0 0 0" type="mesh" mesh="mainshaft_synchro_12_rear"/>
      <geom name="mainshaft_gear_1st" class="sm465_collision" pos="0 0 0.0345" quat="1 0 0 0" type="mesh" mesh="mainshaft_gear_1st"/>
    </body>
  </worldbody>

  <keyframe>
    <key name="start"/>
    <key name="goal" qpos="0 0 0.5 1 0 0 0"/>
  </keyframe>
</mujoco>
