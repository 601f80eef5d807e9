<mujoco model="sm465">
  <compiler angle="radian" meshdir="assets"/>

  <size nkey="2"/>

  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="2" density="0"/>
    </default>
    <default class="collision">
      <geom group="3" rgba="0.3 0.8 0.35 0.5" density="0"/>
    </default>
  </default>

  <asset>
    <material name="countershaft" shininess="0.6" rgba="0.95 0.55 0.15 1"/>
    <material name="case" shininess="0.6" rgba="0.35 0.55 0.85 0.3"/>
    <material name="mainshaft" shininess="0.6" rgba="0.78 0.22 0.2 1"/>
    <mesh name="countershaft_visual" content_type="model/stl" file="countershaft_visual.stl"/>
    <mesh name="countershaft_core" content_type="model/stl" file="countershaft_core.stl"/>
    <mesh name="countershaft_counter_1st" content_type="model/stl" file="countershaft_counter_1st.stl"/>
    <mesh name="countershaft_counter_reverse" content_type="model/stl" file="countershaft_counter_reverse.stl"/>
    <mesh name="countershaft_counter_2nd" content_type="model/stl" file="countershaft_counter_2nd.stl"/>
    <mesh name="countershaft_counter_3rd" content_type="model/stl" file="countershaft_counter_3rd.stl"/>
    <mesh name="countershaft_counter_drive" content_type="model/stl" file="countershaft_counter_drive.stl"/>
    <mesh name="case_visual" content_type="model/stl" file="case_visual.stl"/>
    <mesh name="case_end_px_counter_00" content_type="model/stl" file="case_end_px_counter_00.stl"/>
    <mesh name="case_end_px_counter_01" content_type="model/stl" file="case_end_px_counter_01.stl"/>
    <mesh name="case_end_px_counter_02" content_type="model/stl" file="case_end_px_counter_02.stl"/>
    <mesh name="case_end_px_counter_03" content_type="model/stl" file="case_end_px_counter_03.stl"/>
    <mesh name="case_end_px_counter_04" content_type="model/stl" file="case_end_px_counter_04.stl"/>
    <mesh name="case_end_px_counter_05" content_type="model/stl" file="case_end_px_counter_05.stl"/>
    <mesh name="case_end_px_counter_06" content_type="model/stl" file="case_end_px_counter_06.stl"/>
    <mesh name="case_end_px_counter_07" content_type="model/stl" file="case_end_px_counter_07.stl"/>
    <mesh name="case_end_px_counter_08" content_type="model/stl" file="case_end_px_counter_08.stl"/>
    <mesh name="case_end_px_counter_09" content_type="model/stl" file="case_end_px_counter_09.stl"/>
    <mesh name="case_end_px_counter_10" content_type="model/stl" file="case_end_px_counter_10.stl"/>
    <mesh name="case_end_px_counter_11" content_type="model/stl" file="case_end_px_counter_11.stl"/>
    <mesh name="case_end_px_counter_12" content_type="model/stl" file="case_end_px_counter_12.stl"/>
    <mesh name="case_end_px_counter_13" content_type="model/stl" file="case_end_px_counter_13.stl"/>
    <mesh name="case_end_px_counter_14" content_type="model/stl" file="case_end_px_counter_14.stl"/>
    <mesh name="case_end_px_counter_15" content_type="model/stl" file="case_end_px_counter_15.stl"/>
    <mesh name="case_end_px_counter_16" content_type="model/stl" file="case_end_px_counter_16.stl"/>
    <mesh name="case_end_px_counter_17" content_type="model/stl" file="case_end_px_counter_17.stl"/>
    <mesh name="case_end_px_counter_18" content_type="model/stl" file="case_end_px_counter_18.stl"/>
    <mesh name="case_end_px_counter_19" content_type="model/stl" file="case_end_px_counter_19.stl"/>
    <mesh name="case_end_px_counter_20" content_type="model/stl" file="case_end_px_counter_20.stl"/>
    <mesh name="case_end_px_counter_21" content_type="model/stl" file="case_end_px_counter_21.stl"/>
    <mesh name="case_end_px_counter_22" content_type="model/stl" file="case_end_px_counter_22.stl"/>
    <mesh name="case_end_px_counter_23" content_type="model/stl" file="case_end_px_counter_23.stl"/>
    <mesh name="case_end_px_counter_24" content_type="model/stl" file="case_end_px_counter_24.stl"/>
    <mesh name="case_end_px_counter_25" content_type="model/stl" file="case_end_px_counter_25.stl"/>
    <mesh name="case_end_px_counter_26" content_type="model/stl" file="case_end_px_counter_26.stl"/>
    <mesh name="case_end_px_counter_27" content_type="model/stl" file="case_end_px_counter_27.stl"/>
    <mesh name="case_end_px_counter_28" content_type="model/stl" file="case_end_px_counter_28.stl"/>
    <mesh name="case_end_px_counter_29" content_type="model/stl" file="case_end_px_counter_29.stl"/>
    <mesh name="case_end_px_counter_30" content_type="model/stl" file="case_end_px_counter_30.stl"/>
    <mesh name="case_end_px_counter_31" content_type="model/stl" file="case_end_px_counter_31.stl"/>
    <mesh name="case_end_px_counter_32" content_type="model/stl" file="case_end_px_counter_32.stl"/>
    <mesh name="case_end_px_counter_33" content_type="model/stl" file="case_end_px_counter_33.stl"/>
    <mesh name="case_end_px_counter_34" content_type="model/stl" file="case_end_px_counter_34.stl"/>
    <mesh name="case_end_px_counter_35" content_type="model/stl" file="case_end_px_counter_35.stl"/>
    <mesh name="case_end_px_counter_36" content_type="model/stl" file="case_end_px_counter_36.stl"/>
    <mesh name="case_end_px_counter_37" content_type="model/stl" file="case_end_px_counter_37.stl"/>
    <mesh name="case_end_px_counter_38" content_type="model/stl" file="case_end_px_counter_38.stl"/>
    <mesh name="case_end_px_counter_39" content_type="model/stl" file="case_end_px_counter_39.stl"/>
    <mesh name="case_end_px_counter_40" content_type="model/stl" file="case_end_px_counter_40.stl"/>
    <mesh name="case_end_px_counter_41" content_type="model/stl" file="case_end_px_counter_41.stl"/>
    <mesh name="case_end_px_counter_42" content_type="model/stl" file="case_end_px_counter_42.stl"/>
    <mesh name="case_end_px_counter_43" content_type="model/stl" file="case_end_px_counter_43.stl"/>
    <mesh name="case_end_px_counter_44" content_type="model/stl" file="case_end_px_counter_44.stl"/>
    <mesh name="case_end_px_counter_45" content_type="model/stl" file="case_end_px_counter_45.stl"/>
    <mesh name="case_end_px_counter_46" content_type="model/stl" file="case_end_px_counter_46.stl"/>
    <mesh name="case_end_px_counter_47" content_type="model/stl" file="case_end_px_counter_47.stl"/>
    <mesh name="case_end_px_counter_48" content_type="model/stl" file="case_end_px_counter_48.stl"/>
    <mesh name="case_end_px_counter_49" content_type="model/stl" file="case_end_px_counter_49.stl"/>
    <mesh name="case_end_px_counter_50" content_type="model/stl" file="case_end_px_counter_50.stl"/>
    <mesh name="case_end_px_counter_51" content_type="model/stl" file="case_end_px_counter_51.stl"/>
    <mesh name="case_end_px_counter_52" content_type="model/stl" file="case_end_px_counter_52.stl"/>
    <mesh name="case_end_px_counter_53" content_type="model/stl" file="case_end_px_counter_53.stl"/>
    <mesh name="case_end_px_counter_54" content_type="model/stl" file="case_end_px_counter_54.stl"/>
    <mesh name="case_end_px_counter_55" content_type="model/stl" file="case_end_px_counter_55.stl"/>
    <mesh name="case_end_px_counter_56" content_type="model/stl" file="case_end_px_counter_56.stl"/>
    <mesh name="case_end_px_counter_57" content_type="model/stl" file="case_end_px_counter_57.stl"/>
    <mesh name="case_end_px_counter_58" content_type="model/stl" file="case_end_px_counter_58.stl"/>
    <mesh name="case_end_px_counter_59" content_type="model/stl" file="case_end_px_counter_59.stl"/>
    <mesh name="case_end_px_counter_60" content_type="model/stl" file="case_end_px_counter_60.stl"/>
    <mesh name="case_end_px_counter_61" content_type="model/stl" file="case_end_px_counter_61.stl"/>
    <mesh name="case_end_px_counter_62" content_type="model/stl" file="case_end_px_counter_62.stl"/>
    <mesh name="case_end_px_counter_63" content_type="model/stl" file="case_end_px_counter_63.stl"/>
    <mesh name="case_end_px_main_00" content_type="model/stl" file="case_end_px_main_00.stl"/>
    <mesh name="case_end_px_main_01" content_type="model/stl" file="case_end_px_main_01.stl"/>
    <mesh name="case_end_px_main_02" content_type="model/stl" file="case_end_px_main_02.stl"/>
    <mesh name="case_end_px_main_03" content_type="model/stl" file="case_end_px_main_03.stl"/>
    <mesh name="case_end_px_main_04" content_type="model/stl" file="case_end_px_main_04.stl"/>
    <mesh name="case_end_px_main_05" content_type="model/stl" file="case_end_px_main_05.stl"/>
    <mesh name="case_end_px_main_06" content_type="model/stl" file="case_end_px_main_06.stl"/>
    <mesh name="case_end_px_main_07" content_type="model/stl" file="case_end_px_main_07.stl"/>
    <mesh name="case_end_px_main_08" content_type="model/stl" file="case_end_px_main_08.stl"/>
    <mesh name="case_end_px_main_09" content_type="model/stl" file="case_end_px_main_09.stl"/>
    <mesh name="case_end_px_main_10" content_type="model/stl" file="case_end_px_main_10.stl"/>
    <mesh name="case_end_px_main_11" content_type="model/stl" file="case_end_px_main_11.stl"/>
    <mesh name="case_end_px_main_12" content_type="model/stl" file="case_end_px_main_12.stl"/>
    <mesh name="case_end_px_main_13" content_type="model/stl" file="case_end_px_main_13.stl"/>
    <mesh name="case_end_px_main_14" content_type="model/stl" file="case_end_px_main_14.stl"/>
    <mesh name="case_end_px_main_15" content_type="model/stl" file="case_end_px_main_15.stl"/>
    <mesh name="case_end_px_main_16" content_type="model/stl" file="case_end_px_main_16.stl"/>
    <mesh name="case_end_px_main_17" content_type="model/stl" file="case_end_px_main_17.stl"/>
    <mesh name="case_end_px_main_18" content_type="model/stl" file="case_end_px_main_18.stl"/>
    <mesh name="case_end_px_main_19" content_type="model/stl" file="case_end_px_main_19.stl"/>
    <mesh name="case_end_px_main_20" content_type="model/stl" file="case_end_px_main_20.stl"/>
    <mesh name="case_end_px_main_21" content_type="model/stl" file="case_end_px_main_21.stl"/>
    <mesh name="case_end_px_main_22" content_type="model/stl" file="case_end_px_main_22.stl"/>
    <mesh name="case_end_px_main_23" content_type="model/stl" file="case_end_px_main_23.stl"/>
    <mesh name="case_end_px_main_24" content_type="model/stl" file="case_end_px_main_24.stl"/>
    <mesh name="case_end_px_main_25" content_type="model/stl" file="case_end_px_main_25.stl"/>
    <mesh name="case_end_px_main_26" content_type="model/stl" file="case_end_px_main_26.stl"/>
    <mesh name="case_end_px_main_27" content_type="model/stl" file="case_end_px_main_27.stl"/>
    <mesh name="case_end_px_main_28" content_type="model/stl" file="case_end_px_main_28.stl"/>
    <mesh name="case_end_px_main_29" content_type="model/stl" file="case_end_px_main_29.stl"/>
    <mesh name="case_end_px_main_30" content_type="model/stl" file="case_end_px_main_30.stl"/>
    <mesh name="case_end_px_main_31" content_type="model/stl" file="case_end_px_main_31.stl"/>
    <mesh name="case_end_px_main_32" content_type="model/stl" file="case_end_px_main_32.stl"/>
    <mesh name="case_end_px_main_33" content_type="model/stl" file="case_end_px_main_33.stl"/>
    <mesh name="case_end_px_main_34" content_type="model/stl" file="case_end_px_main_34.stl"/>
    <mesh name="case_end_px_main_35" content_type="model/stl" file="case_end_px_main_35.stl"/>
    <mesh name="case_end_px_main_36" content_type="model/stl" file="case_end_px_main_36.stl"/>
    <mesh name="case_end_px_main_37" content_type="model/stl" file="case_end_px_main_37.stl"/>
    <mesh name="case_end_px_main_38" content_type="model/stl" file="case_end_px_main_38.stl"/>
    <mesh name="case_end_px_main_39" content_type="model/stl" file="case_end_px_main_39.stl"/>
    <mesh name="case_end_px_main_40" content_type="model/stl" file="case_end_px_main_40.stl"/>
    <mesh name="case_end_px_main_41" content_type="model/stl" file="case_end_px_main_41.stl"/>
    <mesh name="case_end_px_main_42" content_type="model/stl" file="case_end_px_main_42.stl"/>
    <mesh name="case_end_px_main_43" content_type="model/stl" file="case_end_px_main_43.stl"/>
    <mesh name="case_end_px_main_44" content_type="model/stl" file="case_end_px_main_44.stl"/>
    <mesh name="case_end_px_main_45" content_type="model/stl" file="case_end_px_main_45.stl"/>
    <mesh name="case_end_px_main_46" content_type="model/stl" file="case_end_px_main_46.stl"/>
    <mesh name="case_end_px_main_47" content_type="model/stl" file="case_end_px_main_47.stl"/>
    <mesh name="case_end_px_main_48" content_type="model/stl" file="case_end_px_main_48.stl"/>
    <mesh name="case_end_px_main_49" content_type="model/stl" file="case_end_px_main_49.stl"/>
    <mesh name="case_end_px_main_50" content_type="model/stl" file="case_end_px_main_50.stl"/>
    <mesh name="case_end_px_main_51" content_type="model/stl" file="case_end_px_main_51.stl"/>
    <mesh name="case_end_px_main_52" content_type="model/stl" file="case_end_px_main_52.stl"/>
    <mesh name="case_end_px_main_53" content_type="model/stl" file="case_end_px_main_53.stl"/>
    <mesh name="case_end_px_main_54" content_type="model/stl" file="case_end_px_main_54.stl"/>
    <mesh name="case_end_px_main_55" content_type="model/stl" file="case_end_px_main_55.stl"/>
    <mesh name="case_end_px_main_56" content_type="model/stl" file="case_end_px_main_56.stl"/>
    <mesh name="case_end_px_main_57" content_type="model/stl" file="case_end_px_main_57.stl"/>
    <mesh name="case_end_px_main_58" content_type="model/stl" file="case_end_px_main_58.stl"/>
    <mesh name="case_end_px_main_59" content_type="model/stl" file="case_end_px_main_59.stl"/>
    <mesh name="case_end_px_main_60" content_type="model/stl" file="case_end_px_main_60.stl"/>
    <mesh name="case_end_px_main_61" content_type="model/stl" file="case_end_px_main_61.stl"/>
    <mesh name="case_end_px_main_62" content_type="model/stl" file="case_end_px_main_62.stl"/>
    <mesh name="case_end_px_main_63" content_type="model/stl" file="case_end_px_main_63.stl"/>
    <mesh name="case_end_nx_counter_00" content_type="model/stl" file="case_end_nx_counter_00.stl"/>
    <mesh name="case_end_nx_counter_01" content_type="model/stl" file="case_end_nx_counter_01.stl"/>
    <mesh name="case_end_nx_counter_02" content_type="model/stl" file="case_end_nx_counter_02.stl"/>
    <mesh name="case_end_nx_counter_03" content_type="model/stl" file="case_end_nx_counter_03.stl"/>
    <mesh name="case_end_nx_counter_04" content_type="model/stl" file="case_end_nx_counter_04.stl"/>
    <mesh name="case_end_nx_counter_05" content_type="model/stl" file="case_end_nx_counter_05.stl"/>
    <mesh name="case_end_nx_counter_06" content_type="model/stl" file="case_end_nx_counter_06.stl"/>
    <mesh name="case_end_nx_counter_07" content_type="model/stl" file="case_end_nx_counter_07.stl"/>
    <mesh name="case_end_nx_counter_08" content_type="model/stl" file="case_end_nx_counter_08.stl"/>
    <mesh name="case_end_nx_counter_09" content_type="model/stl" file="case_end_nx_counter_09.stl"/>
    <mesh name="case_end_nx_counter_10" content_type="model/stl" file="case_end_nx_counter_10.stl"/>
    <mesh name="case_end_nx_counter_11" content_type="model/stl" file="case_end_nx_counter_11.stl"/>
    <mesh name="case_end_nx_counter_12" content_type="model/stl" file="case_end_nx_counter_12.stl"/>
    <mesh name="case_end_nx_counter_13" content_type="model/stl" file="case_end_nx_counter_13.stl"/>
    <mesh name="case_end_nx_counter_14" content_type="model/stl" file="case_end_nx_counter_14.stl"/>
    <mesh name="case_end_nx_counter_15" content_type="model/stl" file="case_end_nx_counter_15.stl"/>
    <mesh name="case_end_nx_counter_16" content_type="model/stl" file="case_end_nx_counter_16.stl"/>
    <mesh name="case_end_nx_counter_17" content_type="model/stl" file="case_end_nx_counter_17.stl"/>
    <mesh name="case_end_nx_counter_18" content_type="model/stl" file="case_end_nx_counter_18.stl"/>
    <mesh name="case_end_nx_counter_19" content_type="model/stl" file="case_end_nx_counter_19.stl"/>
    <mesh name="case_end_nx_counter_20" content_type="model/stl" file="case_end_nx_counter_20.stl"/>
    <mesh name="case_end_nx_counter_21" content_type="model/stl" file="case_end_nx_counter_21.stl"/>
    <mesh name="case_end_nx_counter_22" content_type="model/stl" file="case_end_nx_counter_22.stl"/>
    <mesh name="case_end_nx_counter_23" content_type="model/stl" file="case_end_nx_counter_23.stl"/>
    <mesh name="case_end_nx_counter_24" content_type="model/stl" file="case_end_nx_counter_24.stl"/>
    <mesh name="case_end_nx_counter_25" content_type="model/stl" file="case_end_nx_counter_25.stl"/>
    <mesh name="case_end_nx_counter_26" content_type="model/stl" file="case_end_nx_counter_26.stl"/>
    <mesh name="case_end_nx_counter_27" content_type="model/stl" file="case_end_nx_counter_27.stl"/>
    <mesh name="case_end_nx_counter_28" content_type="model/stl" file="case_end_nx_counter_28.stl"/>
    <mesh name="case_end_nx_counter_29" content_type="model/stl" file="case_end_nx_counter_29.stl"/>
    <mesh name="case_end_nx_counter_30" content_type="model/stl" file="case_end_nx_counter_30.stl"/>
    <mesh name="case_end_nx_counter_31" content_type="model/stl" file="case_end_nx_counter_31.stl"/>
    <mesh name="case_end_nx_counter_32" content_type="model/stl" file="case_end_nx_counter_32.stl"/>
    <mesh name="case_end_nx_counter_33" content_type="model/stl" file="case_end_nx_counter_33.stl"/>
    <mesh name="case_end_nx_counter_34" content_type="model/stl" file="case_end_nx_counter_34.stl"/>
    <mesh name="case_end_nx_counter_35" content_type="model/stl" file="case_end_nx_counter_35.stl"/>
    <mesh name="case_end_nx_counter_36" content_type="model/stl" file="case_end_nx_counter_36.stl"/>
    <mesh name="case_end_nx_counter_37" content_type="model/stl" file="case_end_nx_counter_37.stl"/>
    <mesh name="case_end_nx_counter_38" content_type="model/stl" file="case_end_nx_counter_38.stl"/>
    <mesh name="case_end_nx_counter_39" content_type="model/stl" file="case_end_nx_counter_39.stl"/>
    <mesh name="case_end_nx_counter_40" content_type="model/stl" file="case_end_nx_counter_40.stl"/>
    <mesh name="case_end_nx_counter_41" content_type="model/stl" file="case_end_nx_counter_41.stl"/>
    <mesh name="case_end_nx_counter_42" content_type="model/stl" file="case_end_nx_counter_42.stl"/>
    <mesh name="case_end_nx_counter_43" content_type="model/stl" file="case_end_nx_counter_43.stl"/>
    <mesh name="case_end_nx_counter_44" content_type="model/stl" file="case_end_nx_counter_44.stl"/>
    <mesh name="case_end_nx_counter_45" content_type="model/stl" file="case_end_nx_counter_45.stl"/>
    <mesh name="case_end_nx_counter_46" content_type="model/stl" file="case_end_nx_counter_46.stl"/>
    <mesh name="case_end_nx_counter_47" content_type="model/stl" file="case_end_nx_counter_47.stl"/>
    <mesh name="case_end_nx_counter_48" content_type="model/stl" file="case_end_nx_counter_48.stl"/>
    <mesh name="case_end_nx_counter_49" content_type="model/stl" file="case_end_nx_counter_49.stl"/>
    <mesh name="case_end_nx_counter_50" content_type="model/stl" file="case_end_nx_counter_50.stl"/>
    <mesh name="case_end_nx_counter_51" content_type="model/stl" file="case_end_nx_counter_51.stl"/>
    <mesh name="case_end_nx_counter_52" content_type="model/stl" file="case_end_nx_counter_52.stl"/>
    <mesh name="case_end_nx_counter_53" content_type="model/stl" file="case_end_nx_counter_53.stl"/>
    <mesh name="case_end_nx_counter_54" content_type="model/stl" file="case_end_nx_counter_54.stl"/>
    <mesh name="case_end_nx_counter_55" content_type="model/stl" file="case_end_nx_counter_55.stl"/>
    <mesh name="case_end_nx_counter_56" content_type="model/stl" file="case_end_nx_counter_56.stl"/>
    <mesh name="case_end_nx_counter_57" content_type="model/stl" file="case_end_nx_counter_57.stl"/>
    <mesh name="case_end_nx_counter_58" content_type="model/stl" file="case_end_nx_counter_58.stl"/>
    <mesh name="case_end_nx_counter_59" content_type="model/stl" file="case_end_nx_counter_59.stl"/>
    <mesh name="case_end_nx_counter_60" content_type="model/stl" file="case_end_nx_counter_60.stl"/>
    <mesh name="case_end_nx_counter_61" content_type="model/stl" file="case_end_nx_counter_61.stl"/>
    <mesh name="case_end_nx_counter_62" content_type="model/stl" file="case_end_nx_counter_62.stl"/>
    <mesh name="case_end_nx_counter_63" content_type="model/stl" file="case_end_nx_counter_63.stl"/>
    <mesh name="case_end_nx_main_00" content_type="model/stl" file="case_end_nx_main_00.stl"/>
    <mesh name="case_end_nx_main_01" content_type="model/stl" file="case_end_nx_main_01.stl"/>
    <mesh name="case_end_nx_main_02" content_type="model/stl" file="case_end_nx_main_02.stl"/>
    <mesh name="case_end_nx_main_03" content_type="model/stl" file="case_end_nx_main_03.stl"/>
    <mesh name="case_end_nx_main_04" content_type="model/stl" file="case_end_nx_main_04.stl"/>
    <mesh name="case_end_nx_main_05" content_type="model/stl" file="case_end_nx_main_05.stl"/>
    <mesh name="case_end_nx_main_06" content_type="model/stl" file="case_end_nx_main_06.stl"/>
    <mesh name="case_end_nx_main_07" content_type="model/stl" file="case_end_nx_main_07.stl"/>
    <mesh name="case_end_nx_main_08" content_type="model/stl" file="case_end_nx_main_08.stl"/>
    <mesh name="case_end_nx_main_09" content_type="model/stl" file="case_end_nx_main_09.stl"/>
    <mesh name="case_end_nx_main_10" content_type="model/stl" file="case_end_nx_main_10.stl"/>
    <mesh name="case_end_nx_main_11" content_type="model/stl" file="case_end_nx_main_11.stl"/>
    <mesh name="case_end_nx_main_12" content_type="model/stl" file="case_end_nx_main_12.stl"/>
    <mesh name="case_end_nx_main_13" content_type="model/stl" file="case_end_nx_main_13.stl"/>
    <mesh name="case_end_nx_main_14" content_type="model/stl" file="case_end_nx_main_14.stl"/>
    <mesh name="case_end_nx_main_15" content_type="model/stl" file="case_end_nx_main_15.stl"/>
    <mesh name="case_end_nx_main_16" content_type="model/stl" file="case_end_nx_main_16.stl"/>
    <mesh name="case_end_nx_main_17" content_type="model/stl" file="case_end_nx_main_17.stl"/>
    <mesh name="case_end_nx_main_18" content_type="model/stl" file="case_end_nx_main_18.stl"/>
    <mesh name="case_end_nx_main_19" content_type="model/stl" file="case_end_nx_main_19.stl"/>
    <mesh name="case_end_nx_main_20" content_type="model/stl" file="case_end_nx_main_20.stl"/>
    <mesh name="case_end_nx_main_21" content_type="model/stl" file="case_end_nx_main_21.stl"/>
    <mesh name="case_end_nx_main_22" content_type="model/stl" file="case_end_nx_main_22.stl"/>
    <mesh name="case_end_nx_main_23" content_type="model/stl" file="case_end_nx_main_23.stl"/>
    <mesh name="case_end_nx_main_24" content_type="model/stl" file="case_end_nx_main_24.stl"/>
    <mesh name="case_end_nx_main_25" content_type="model/stl" file="case_end_nx_main_25.stl"/>
    <mesh name="case_end_nx_main_26" content_type="model/stl" file="case_end_nx_main_26.stl"/>
    <mesh name="case_end_nx_main_27" content_type="model/stl" file="case_end_nx_main_27.stl"/>
    <mesh name="case_end_nx_main_28" content_type="model/stl" file="case_end_nx_main_28.stl"/>
    <mesh name="case_end_nx_main_29" content_type="model/stl" file="case_end_nx_main_29.stl"/>
    <mesh name="case_end_nx_main_30" content_type="model/stl" file="case_end_nx_main_30.stl"/>
    <mesh name="case_end_nx_main_31" content_type="model/stl" file="case_end_nx_main_31.stl"/>
    <mesh name="case_end_nx_main_32" content_type="model/stl" file="case_end_nx_main_32.stl"/>
    <mesh name="case_end_nx_main_33" content_type="model/stl" file="case_end_nx_main_33.stl"/>
    <mesh name="case_end_nx_main_34" content_type="model/stl" file="case_end_nx_main_34.stl"/>
    <mesh name="case_end_nx_main_35" content_type="model/stl" file="case_end_nx_main_35.stl"/>
    <mesh name="case_end_nx_main_36" content_type="model/stl" file="case_end_nx_main_36.stl"/>
    <mesh name="case_end_nx_main_37" content_type="model/stl" file="case_end_nx_main_37.stl"/>
    <mesh name="case_end_nx_main_38" content_type="model/stl" file="case_end_nx_main_38.stl"/>
    <mesh name="case_end_nx_main_39" content_type="model/stl" file="case_end_nx_main_39.stl"/>
    <mesh name="case_end_nx_main_40" content_type="model/stl" file="case_end_nx_main_40.stl"/>
    <mesh name="case_end_nx_main_41" content_type="model/stl" file="case_end_nx_main_41.stl"/>
    <mesh name="case_end_nx_main_42" content_type="model/stl" file="case_end_nx_main_42.stl"/>
    <mesh name="case_end_nx_main_43" content_type="model/stl" file="case_end_nx_main_43.stl"/>
    <mesh name="case_end_nx_main_44" content_type="model/stl" file="case_end_nx_main_44.stl"/>
    <mesh name="case_end_nx_main_45" content_type="model/stl" file="case_end_nx_main_45.stl"/>
    <mesh name="case_end_nx_main_46" content_type="model/stl" file="case_end_nx_main_46.stl"/>
    <mesh name="case_end_nx_main_47" content_type="model/stl" file="case_end_nx_main_47.stl"/>
    <mesh name="case_end_nx_main_48" content_type="model/stl" file="case_end_nx_main_48.stl"/>
    <mesh name="case_end_nx_main_49" content_type="model/stl" file="case_end_nx_main_49.stl"/>
    <mesh name="case_end_nx_main_50" content_type="model/stl" file="case_end_nx_main_50.stl"/>
    <mesh name="case_end_nx_main_51" content_type="model/stl" file="case_end_nx_main_51.stl"/>
    <mesh name="case_end_nx_main_52" content_type="model/stl" file="case_end_nx_main_52.stl"/>
    <mesh name="case_end_nx_main_53" content_type="model/stl" file="case_end_nx_main_53.stl"/>
    <mesh name="case_end_nx_main_54" content_type="model/stl" file="case_end_nx_main_54.stl"/>
    <mesh name="case_end_nx_main_55" content_type="model/stl" file="case_end_nx_main_55.stl"/>
    <mesh name="case_end_nx_main_56" content_type="model/stl" file="case_end_nx_main_56.stl"/>
    <mesh name="case_end_nx_main_57" content_type="model/stl" file="case_end_nx_main_57.stl"/>
    <mesh name="case_end_nx_main_58" content_type="model/stl" file="case_end_nx_main_58.stl"/>
    <mesh name="case_end_nx_main_59" content_type="model/stl" file="case_end_nx_main_59.stl"/>
    <mesh name="case_end_nx_main_60" content_type="model/stl" file="case_end_nx_main_60.stl"/>
    <mesh name="case_end_nx_main_61" content_type="model/stl" file="case_end_nx_main_61.stl"/>
    <mesh name="case_end_nx_main_62" content_type="model/stl" file="case_end_nx_main_62.stl"/>
    <mesh name="case_end_nx_main_63" content_type="model/stl" file="case_end_nx_main_63.stl"/>
    <mesh name="mainshaft_visual" content_type="model/stl" file="mainshaft_visual.stl"/>
    <mesh name="mainshaft_core" content_type="model/stl" file="mainshaft_core.stl"/>
    <mesh name="mainshaft_synchro_34_front" content_type="model/stl" file="mainshaft_synchro_34_front.stl"/>
    <mesh name="mainshaft_collar_34" content_type="model/stl" file="mainshaft_collar_34.stl"/>
    <mesh name="mainshaft_synchro_34_rear" content_type="model/stl" file="mainshaft_synchro_34_rear.stl"/>
    <mesh name="mainshaft_gear_3rd" content_type="model/stl" file="mainshaft_gear_3rd.stl"/>
    <mesh name="mainshaft_gear_2nd" content_type="model/stl" file="mainshaft_gear_2nd.stl"/>
    <mesh name="mainshaft_synchro_12_front" content_type="model/stl" file="mainshaft_synchro_12_front.stl"/>
    <mesh name="mainshaft_gear_reverse" content_type="model/stl" file="mainshaft_gear_reverse.stl"/>
    <mesh name="mainshaft_collar_12" content_type="model/stl" file="mainshaft_collar_12.stl"/>
    <mesh name="mainshaft_synchro_12_rear" content_type="model/stl" file="mainshaft_synchro_12_rear.stl"/>
    <mesh name="mainshaft_gear_1st" content_type="model/stl" file="mainshaft_gear_1st.stl"/>
  </asset>

  <worldbody>
    <body name="countershaft" pos="0 0 0.1125" quat="0 -0.707107 0 0.707107">
      <geom name="countershaft_visual" class="visual" type="mesh" material="countershaft" mesh="countershaft_visual"/>
      <geom name="countershaft_core" class="collision" type="mesh" mesh="countershaft_core"/>
      <geom name="countershaft_counter_1st" class="collision" pos="0 0 -0.1145" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_1st"/>
      <geom name="countershaft_counter_reverse" class="collision" pos="0 0 -0.0515" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_reverse"/>
      <geom name="countershaft_counter_2nd" class="collision" pos="0 0 -0.0185" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_2nd"/>
      <geom name="countershaft_counter_3rd" class="collision" pos="0 0 0.0065" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_3rd"/>
      <geom name="countershaft_counter_drive" class="collision" pos="0 0 0.1225" quat="1 0 0 0" type="mesh" mesh="countershaft_counter_drive"/>
    </body>
    <body name="case">
      <geom name="case_visual" class="visual" pos="0 0 0.15" quat="1 0 0 0" type="mesh" material="case" mesh="case_visual"/>
      <geom name="case_base" class="collision" size="0.14 0.105 0.0125" type="box"/>
      <geom name="case_end_px_counter_00" class="collision" pos="0.1525 0.0485 0.1177" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_00"/>
      <geom name="case_end_px_counter_01" class="collision" pos="0.1525 0.0482 0.1226" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_01"/>
      <geom name="case_end_px_counter_02" class="collision" pos="0.1525 0.0476 0.1276" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_02"/>
      <geom name="case_end_px_counter_03" class="collision" pos="0.1525 0.0468 0.1328" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_03"/>
      <geom name="case_end_px_counter_04" class="collision" pos="0.1525 0.0459 0.1383" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_04"/>
      <geom name="case_end_px_counter_05" class="collision" pos="0.1525 0.0448 0.1441" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_05"/>
      <geom name="case_end_px_counter_06" class="collision" pos="0.1525 0.0436 0.1505" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_06"/>
      <geom name="case_end_px_counter_07" class="collision" pos="0.1525 0.0422 0.1547" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_07"/>
      <geom name="case_end_px_counter_08" class="collision" pos="0.1525 0.038 0.1561" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_08"/>
      <geom name="case_end_px_counter_09" class="collision" pos="0.1525 0.0316 0.1573" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_09"/>
      <geom name="case_end_px_counter_10" class="collision" pos="0.1525 0.0258 0.1584" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_10"/>
      <geom name="case_end_px_counter_11" class="collision" pos="0.1525 0.0203 0.1593" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_11"/>
      <geom name="case_end_px_counter_12" class="collision" pos="0.1525 0.0151 0.1601" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_12"/>
      <geom name="case_end_px_counter_13" class="collision" pos="0.1525 0.0101 0.1607" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_13"/>
      <geom name="case_end_px_counter_14" class="collision" pos="0.1525 0.0052 0.161" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_14"/>
      <geom name="case_end_px_counter_15" class="collision" pos="0.1525 0 0.1612" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_15"/>
      <geom name="case_end_px_counter_16" class="collision" pos="0.1525 -0.0052 0.161" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_16"/>
      <geom name="case_end_px_counter_17" class="collision" pos="0.1525 -0.0101 0.1607" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_17"/>
      <geom name="case_end_px_counter_18" class="collision" pos="0.1525 -0.0151 0.1601" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_18"/>
      <geom name="case_end_px_counter_19" class="collision" pos="0.1525 -0.0203 0.1593" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_19"/>
      <geom name="case_end_px_counter_20" class="collision" pos="0.1525 -0.0258 0.1584" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_20"/>
      <geom name="case_end_px_counter_21" class="collision" pos="0.1525 -0.0316 0.1573" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_21"/>
      <geom name="case_end_px_counter_22" class="collision" pos="0.1525 -0.038 0.1561" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_22"/>
      <geom name="case_end_px_counter_23" class="collision" pos="0.1525 -0.0422 0.1547" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_23"/>
      <geom name="case_end_px_counter_24" class="collision" pos="0.1525 -0.0436 0.1505" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_24"/>
      <geom name="case_end_px_counter_25" class="collision" pos="0.1525 -0.0448 0.1441" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_25"/>
      <geom name="case_end_px_counter_26" class="collision" pos="0.1525 -0.0459 0.1383" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_26"/>
      <geom name="case_end_px_counter_27" class="collision" pos="0.1525 -0.0468 0.1328" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_27"/>
      <geom name="case_end_px_counter_28" class="collision" pos="0.1525 -0.0476 0.1276" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_28"/>
      <geom name="case_end_px_counter_29" class="collision" pos="0.1525 -0.0482 0.1226" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_29"/>
      <geom name="case_end_px_counter_30" class="collision" pos="0.1525 -0.0485 0.1177" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_30"/>
      <geom name="case_end_px_counter_31" class="collision" pos="0.1525 -0.0487 0.1125" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_31"/>
      <geom name="case_end_px_counter_32" class="collision" pos="0.1525 -0.0485 0.1073" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_32"/>
      <geom name="case_end_px_counter_33" class="collision" pos="0.1525 -0.0482 0.1024" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_33"/>
      <geom name="case_end_px_counter_34" class="collision" pos="0.1525 -0.0476 0.0974" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_34"/>
      <geom name="case_end_px_counter_35" class="collision" pos="0.1525 -0.0468 0.0922" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_35"/>
      <geom name="case_end_px_counter_36" class="collision" pos="0.1525 -0.0459 0.0867" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_36"/>
      <geom name="case_end_px_counter_37" class="collision" pos="0.1525 -0.0448 0.0809" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_37"/>
      <geom name="case_end_px_counter_38" class="collision" pos="0.1525 -0.0436 0.0745" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_38"/>
      <geom name="case_end_px_counter_39" class="collision" pos="0.1525 -0.0422 0.0703" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_39"/>
      <geom name="case_end_px_counter_40" class="collision" pos="0.1525 -0.038 0.0689" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_40"/>
      <geom name="case_end_px_counter_41" class="collision" pos="0.1525 -0.0316 0.0677" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_41"/>
      <geom name="case_end_px_counter_42" class="collision" pos="0.1525 -0.0258 0.0666" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_42"/>
      <geom name="case_end_px_counter_43" class="collision" pos="0.1525 -0.0203 0.0657" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_43"/>
      <geom name="case_end_px_counter_44" class="collision" pos="0.1525 -0.0151 0.0649" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_44"/>
      <geom name="case_end_px_counter_45" class="collision" pos="0.1525 -0.0101 0.0643" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_45"/>
      <geom name="case_end_px_counter_46" class="collision" pos="0.1525 -0.0052 0.064" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_46"/>
      <geom name="case_end_px_counter_47" class="collision" pos="0.1525 0 0.0638" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_47"/>
      <geom name="case_end_px_counter_48" class="collision" pos="0.1525 0.0052 0.064" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_48"/>
      <geom name="case_end_px_counter_49" class="collision" pos="0.1525 0.0101 0.0643" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_49"/>
      <geom name="case_end_px_counter_50" class="collision" pos="0.1525 0.0151 0.0649" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_50"/>
      <geom name="case_end_px_counter_51" class="collision" pos="0.1525 0.0203 0.0657" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_51"/>
      <geom name="case_end_px_counter_52" class="collision" pos="0.1525 0.0258 0.0666" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_52"/>
      <geom name="case_end_px_counter_53" class="collision" pos="0.1525 0.0316 0.0677" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_53"/>
      <geom name="case_end_px_counter_54" class="collision" pos="0.1525 0.038 0.0689" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_54"/>
      <geom name="case_end_px_counter_55" class="collision" pos="0.1525 0.0422 0.0703" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_55"/>
      <geom name="case_end_px_counter_56" class="collision" pos="0.1525 0.0436 0.0745" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_56"/>
      <geom name="case_end_px_counter_57" class="collision" pos="0.1525 0.0448 0.0809" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_57"/>
      <geom name="case_end_px_counter_58" class="collision" pos="0.1525 0.0459 0.0867" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_58"/>
      <geom name="case_end_px_counter_59" class="collision" pos="0.1525 0.0468 0.0922" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_59"/>
      <geom name="case_end_px_counter_60" class="collision" pos="0.1525 0.0476 0.0974" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_60"/>
      <geom name="case_end_px_counter_61" class="collision" pos="0.1525 0.0482 0.1024" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_61"/>
      <geom name="case_end_px_counter_62" class="collision" pos="0.1525 0.0485 0.1073" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_62"/>
      <geom name="case_end_px_counter_63" class="collision" pos="0.1525 0.0487 0.1125" quat="1 0 0 0" type="mesh" mesh="case_end_px_counter_63"/>
      <geom name="case_end_px_main_00" class="collision" pos="0.1525 0.0485 0.2327" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_00"/>
      <geom name="case_end_px_main_01" class="collision" pos="0.1525 0.0482 0.2376" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_01"/>
      <geom name="case_end_px_main_02" class="collision" pos="0.1525 0.0476 0.2426" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_02"/>
      <geom name="case_end_px_main_03" class="collision" pos="0.1525 0.0468 0.2478" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_03"/>
      <geom name="case_end_px_main_04" class="collision" pos="0.1525 0.0459 0.2533" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_04"/>
      <geom name="case_end_px_main_05" class="collision" pos="0.1525 0.0448 0.2591" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_05"/>
      <geom name="case_end_px_main_06" class="collision" pos="0.1525 0.0436 0.2655" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_06"/>
      <geom name="case_end_px_main_07" class="collision" pos="0.1525 0.0422 0.2697" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_07"/>
      <geom name="case_end_px_main_08" class="collision" pos="0.1525 0.038 0.2711" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_08"/>
      <geom name="case_end_px_main_09" class="collision" pos="0.1525 0.0316 0.2723" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_09"/>
      <geom name="case_end_px_main_10" class="collision" pos="0.1525 0.0258 0.2734" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_10"/>
      <geom name="case_end_px_main_11" class="collision" pos="0.1525 0.0203 0.2743" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_11"/>
      <geom name="case_end_px_main_12" class="collision" pos="0.1525 0.0151 0.2751" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_12"/>
      <geom name="case_end_px_main_13" class="collision" pos="0.1525 0.0101 0.2757" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_13"/>
      <geom name="case_end_px_main_14" class="collision" pos="0.1525 0.0052 0.276" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_14"/>
      <geom name="case_end_px_main_15" class="collision" pos="0.1525 0 0.2762" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_15"/>
      <geom name="case_end_px_main_16" class="collision" pos="0.1525 -0.0052 0.276" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_16"/>
      <geom name="case_end_px_main_17" class="collision" pos="0.1525 -0.0101 0.2757" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_17"/>
      <geom name="case_end_px_main_18" class="collision" pos="0.1525 -0.0151 0.2751" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_18"/>
      <geom name="case_end_px_main_19" class="collision" pos="0.1525 -0.0203 0.2743" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_19"/>
      <geom name="case_end_px_main_20" class="collision" pos="0.1525 -0.0258 0.2734" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_20"/>
      <geom name="case_end_px_main_21" class="collision" pos="0.1525 -0.0316 0.2723" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_21"/>
      <geom name="case_end_px_main_22" class="collision" pos="0.1525 -0.038 0.2711" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_22"/>
      <geom name="case_end_px_main_23" class="collision" pos="0.1525 -0.0422 0.2697" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_23"/>
      <geom name="case_end_px_main_24" class="collision" pos="0.1525 -0.0436 0.2655" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_24"/>
      <geom name="case_end_px_main_25" class="collision" pos="0.1525 -0.0448 0.2591" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_25"/>
      <geom name="case_end_px_main_26" class="collision" pos="0.1525 -0.0459 0.2533" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_26"/>
      <geom name="case_end_px_main_27" class="collision" pos="0.1525 -0.0468 0.2478" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_27"/>
      <geom name="case_end_px_main_28" class="collision" pos="0.1525 -0.0476 0.2426" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_28"/>
      <geom name="case_end_px_main_29" class="collision" pos="0.1525 -0.0482 0.2376" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_29"/>
      <geom name="case_end_px_main_30" class="collision" pos="0.1525 -0.0485 0.2327" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_30"/>
      <geom name="case_end_px_main_31" class="collision" pos="0.1525 -0.0487 0.2275" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_31"/>
      <geom name="case_end_px_main_32" class="collision" pos="0.1525 -0.0485 0.2223" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_32"/>
      <geom name="case_end_px_main_33" class="collision" pos="0.1525 -0.0482 0.2174" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_33"/>
      <geom name="case_end_px_main_34" class="collision" pos="0.1525 -0.0476 0.2124" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_34"/>
      <geom name="case_end_px_main_35" class="collision" pos="0.1525 -0.0468 0.2072" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_35"/>
      <geom name="case_end_px_main_36" class="collision" pos="0.1525 -0.0459 0.2017" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_36"/>
      <geom name="case_end_px_main_37" class="collision" pos="0.1525 -0.0448 0.1959" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_37"/>
      <geom name="case_end_px_main_38" class="collision" pos="0.1525 -0.0436 0.1895" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_38"/>
      <geom name="case_end_px_main_39" class="collision" pos="0.1525 -0.0422 0.1853" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_39"/>
      <geom name="case_end_px_main_40" class="collision" pos="0.1525 -0.038 0.1839" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_40"/>
      <geom name="case_end_px_main_41" class="collision" pos="0.1525 -0.0316 0.1827" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_41"/>
      <geom name="case_end_px_main_42" class="collision" pos="0.1525 -0.0258 0.1816" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_42"/>
      <geom name="case_end_px_main_43" class="collision" pos="0.1525 -0.0203 0.1807" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_43"/>
      <geom name="case_end_px_main_44" class="collision" pos="0.1525 -0.0151 0.1799" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_44"/>
      <geom name="case_end_px_main_45" class="collision" pos="0.1525 -0.0101 0.1793" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_45"/>
      <geom name="case_end_px_main_46" class="collision" pos="0.1525 -0.0052 0.179" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_46"/>
      <geom name="case_end_px_main_47" class="collision" pos="0.1525 0 0.1788" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_47"/>
      <geom name="case_end_px_main_48" class="collision" pos="0.1525 0.0052 0.179" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_48"/>
      <geom name="case_end_px_main_49" class="collision" pos="0.1525 0.0101 0.1793" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_49"/>
      <geom name="case_end_px_main_50" class="collision" pos="0.1525 0.0151 0.1799" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_50"/>
      <geom name="case_end_px_main_51" class="collision" pos="0.1525 0.0203 0.1807" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_51"/>
      <geom name="case_end_px_main_52" class="collision" pos="0.1525 0.0258 0.1816" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_52"/>
      <geom name="case_end_px_main_53" class="collision" pos="0.1525 0.0316 0.1827" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_53"/>
      <geom name="case_end_px_main_54" class="collision" pos="0.1525 0.038 0.1839" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_54"/>
      <geom name="case_end_px_main_55" class="collision" pos="0.1525 0.0422 0.1853" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_55"/>
      <geom name="case_end_px_main_56" class="collision" pos="0.1525 0.0436 0.1895" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_56"/>
      <geom name="case_end_px_main_57" class="collision" pos="0.1525 0.0448 0.1959" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_57"/>
      <geom name="case_end_px_main_58" class="collision" pos="0.1525 0.0459 0.2017" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_58"/>
      <geom name="case_end_px_main_59" class="collision" pos="0.1525 0.0468 0.2072" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_59"/>
      <geom name="case_end_px_main_60" class="collision" pos="0.1525 0.0476 0.2124" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_60"/>
      <geom name="case_end_px_main_61" class="collision" pos="0.1525 0.0482 0.2174" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_61"/>
      <geom name="case_end_px_main_62" class="collision" pos="0.1525 0.0485 0.2223" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_62"/>
      <geom name="case_end_px_main_63" class="collision" pos="0.1525 0.0487 0.2275" quat="1 0 0 0" type="mesh" mesh="case_end_px_main_63"/>
      <geom name="case_end_px_ny" class="collision" size="0.0125 0.02375 0.1625" pos="0.1525 -0.08125 0.15" type="box"/>
      <geom name="case_end_px_py" class="collision" size="0.0125 0.02375 0.1625" pos="0.1525 0.08125 0.15" type="box"/>
      <geom name="case_end_px_low" class="collision" size="0.0125 0.0575 0.03375" pos="0.1525 0 0.02125" type="box"/>
      <geom name="case_end_px_high" class="collision" size="0.0125 0.0575 0.01375" pos="0.1525 0 0.29875" type="box"/>
      <geom name="case_end_nx_counter_00" class="collision" pos="-0.1525 0.0485 0.1177" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_00"/>
      <geom name="case_end_nx_counter_01" class="collision" pos="-0.1525 0.0482 0.1226" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_01"/>
      <geom name="case_end_nx_counter_02" class="collision" pos="-0.1525 0.0476 0.1276" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_02"/>
      <geom name="case_end_nx_counter_03" class="collision" pos="-0.1525 0.0468 0.1328" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_03"/>
      <geom name="case_end_nx_counter_04" class="collision" pos="-0.1525 0.0459 0.1383" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_04"/>
      <geom name="case_end_nx_counter_05" class="collision" pos="-0.1525 0.0448 0.1441" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_05"/>
      <geom name="case_end_nx_counter_06" class="collision" pos="-0.1525 0.0436 0.1505" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_06"/>
      <geom name="case_end_nx_counter_07" class="collision" pos="-0.1525 0.0422 0.1547" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_07"/>
      <geom name="case_end_nx_counter_08" class="collision" pos="-0.1525 0.038 0.1561" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_08"/>
      <geom name="case_end_nx_counter_09" class="collision" pos="-0.1525 0.0316 0.1573" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_09"/>
      <geom name="case_end_nx_counter_10" class="collision" pos="-0.1525 0.0258 0.1584" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_10"/>
      <geom name="case_end_nx_counter_11" class="collision" pos="-0.1525 0.0203 0.1593" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_11"/>
      <geom name="case_end_nx_counter_12" class="collision" pos="-0.1525 0.0151 0.1601" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_12"/>
      <geom name="case_end_nx_counter_13" class="collision" pos="-0.1525 0.0101 0.1607" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_13"/>
      <geom name="case_end_nx_counter_14" class="collision" pos="-0.1525 0.0052 0.161" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_14"/>
      <geom name="case_end_nx_counter_15" class="collision" pos="-0.1525 0 0.1612" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_15"/>
      <geom name="case_end_nx_counter_16" class="collision" pos="-0.1525 -0.0052 0.161" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_16"/>
      <geom name="case_end_nx_counter_17" class="collision" pos="-0.1525 -0.0101 0.1607" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_17"/>
      <geom name="case_end_nx_counter_18" class="collision" pos="-0.1525 -0.0151 0.1601" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_18"/>
      <geom name="case_end_nx_counter_19" class="collision" pos="-0.1525 -0.0203 0.1593" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_19"/>
      <geom name="case_end_nx_counter_20" class="collision" pos="-0.1525 -0.0258 0.1584" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_20"/>
      <geom name="case_end_nx_counter_21" class="collision" pos="-0.1525 -0.0316 0.1573" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_21"/>
      <geom name="case_end_nx_counter_22" class="collision" pos="-0.1525 -0.038 0.1561" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_22"/>
      <geom name="case_end_nx_counter_23" class="collision" pos="-0.1525 -0.0422 0.1547" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_23"/>
      <geom name="case_end_nx_counter_24" class="collision" pos="-0.1525 -0.0436 0.1505" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_24"/>
      <geom name="case_end_nx_counter_25" class="collision" pos="-0.1525 -0.0448 0.1441" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_25"/>
      <geom name="case_end_nx_counter_26" class="collision" pos="-0.1525 -0.0459 0.1383" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_26"/>
      <geom name="case_end_nx_counter_27" class="collision" pos="-0.1525 -0.0468 0.1328" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_27"/>
      <geom name="case_end_nx_counter_28" class="collision" pos="-0.1525 -0.0476 0.1276" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_28"/>
      <geom name="case_end_nx_counter_29" class="collision" pos="-0.1525 -0.0482 0.1226" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_29"/>
      <geom name="case_end_nx_counter_30" class="collision" pos="-0.1525 -0.0485 0.1177" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_30"/>
      <geom name="case_end_nx_counter_31" class="collision" pos="-0.1525 -0.0487 0.1125" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_31"/>
      <geom name="case_end_nx_counter_32" class="collision" pos="-0.1525 -0.0485 0.1073" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_32"/>
      <geom name="case_end_nx_counter_33" class="collision" pos="-0.1525 -0.0482 0.1024" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_33"/>
      <geom name="case_end_nx_counter_34" class="collision" pos="-0.1525 -0.0476 0.0974" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_34"/>
      <geom name="case_end_nx_counter_35" class="collision" pos="-0.1525 -0.0468 0.0922" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_35"/>
      <geom name="case_end_nx_counter_36" class="collision" pos="-0.1525 -0.0459 0.0867" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_36"/>
      <geom name="case_end_nx_counter_37" class="collision" pos="-0.1525 -0.0448 0.0809" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_37"/>
      <geom name="case_end_nx_counter_38" class="collision" pos="-0.1525 -0.0436 0.0745" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_38"/>
      <geom name="case_end_nx_counter_39" class="collision" pos="-0.1525 -0.0422 0.0703" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_39"/>
      <geom name="case_end_nx_counter_40" class="collision" pos="-0.1525 -0.038 0.0689" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_40"/>
      <geom name="case_end_nx_counter_41" class="collision" pos="-0.1525 -0.0316 0.0677" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_41"/>
      <geom name="case_end_nx_counter_42" class="collision" pos="-0.1525 -0.0258 0.0666" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_42"/>
      <geom name="case_end_nx_counter_43" class="collision" pos="-0.1525 -0.0203 0.0657" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_43"/>
      <geom name="case_end_nx_counter_44" class="collision" pos="-0.1525 -0.0151 0.0649" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_44"/>
      <geom name="case_end_nx_counter_45" class="collision" pos="-0.1525 -0.0101 0.0643" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_45"/>
      <geom name="case_end_nx_counter_46" class="collision" pos="-0.1525 -0.0052 0.064" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_46"/>
      <geom name="case_end_nx_counter_47" class="collision" pos="-0.1525 0 0.0638" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_47"/>
      <geom name="case_end_nx_counter_48" class="collision" pos="-0.1525 0.0052 0.064" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_48"/>
      <geom name="case_end_nx_counter_49" class="collision" pos="-0.1525 0.0101 0.0643" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_49"/>
      <geom name="case_end_nx_counter_50" class="collision" pos="-0.1525 0.0151 0.0649" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_50"/>
      <geom name="case_end_nx_counter_51" class="collision" pos="-0.1525 0.0203 0.0657" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_51"/>
      <geom name="case_end_nx_counter_52" class="collision" pos="-0.1525 0.0258 0.0666" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_52"/>
      <geom name="case_end_nx_counter_53" class="collision" pos="-0.1525 0.0316 0.0677" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_53"/>
      <geom name="case_end_nx_counter_54" class="collision" pos="-0.1525 0.038 0.0689" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_54"/>
      <geom name="case_end_nx_counter_55" class="collision" pos="-0.1525 0.0422 0.0703" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_55"/>
      <geom name="case_end_nx_counter_56" class="collision" pos="-0.1525 0.0436 0.0745" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_56"/>
      <geom name="case_end_nx_counter_57" class="collision" pos="-0.1525 0.0448 0.0809" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_57"/>
      <geom name="case_end_nx_counter_58" class="collision" pos="-0.1525 0.0459 0.0867" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_58"/>
      <geom name="case_end_nx_counter_59" class="collision" pos="-0.1525 0.0468 0.0922" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_59"/>
      <geom name="case_end_nx_counter_60" class="collision" pos="-0.1525 0.0476 0.0974" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_60"/>
      <geom name="case_end_nx_counter_61" class="collision" pos="-0.1525 0.0482 0.1024" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_61"/>
      <geom name="case_end_nx_counter_62" class="collision" pos="-0.1525 0.0485 0.1073" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_62"/>
      <geom name="case_end_nx_counter_63" class="collision" pos="-0.1525 0.0487 0.1125" quat="1 0 0 0" type="mesh" mesh="case_end_nx_counter_63"/>
      <geom name="case_end_nx_main_00" class="collision" pos="-0.1525 0.0485 0.2327" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_00"/>
      <geom name="case_end_nx_main_01" class="collision" pos="-0.1525 0.0482 0.2376" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_01"/>
      <geom name="case_end_nx_main_02" class="collision" pos="-0.1525 0.0476 0.2426" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_02"/>
      <geom name="case_end_nx_main_03" class="collision" pos="-0.1525 0.0468 0.2478" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_03"/>
      <geom name="case_end_nx_main_04" class="collision" pos="-0.1525 0.0459 0.2533" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_04"/>
      <geom name="case_end_nx_main_05" class="collision" pos="-0.1525 0.0448 0.2591" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_05"/>
      <geom name="case_end_nx_main_06" class="collision" pos="-0.1525 0.0436 0.2655" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_06"/>
      <geom name="case_end_nx_main_07" class="collision" pos="-0.1525 0.0422 0.2697" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_07"/>
      <geom name="case_end_nx_main_08" class="collision" pos="-0.1525 0.038 0.2711" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_08"/>
      <geom name="case_end_nx_main_09" class="collision" pos="-0.1525 0.0316 0.2723" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_09"/>
      <geom name="case_end_nx_main_10" class="collision" pos="-0.1525 0.0258 0.2734" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_10"/>
      <geom name="case_end_nx_main_11" class="collision" pos="-0.1525 0.0203 0.2743" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_11"/>
      <geom name="case_end_nx_main_12" class="collision" pos="-0.1525 0.0151 0.2751" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_12"/>
      <geom name="case_end_nx_main_13" class="collision" pos="-0.1525 0.0101 0.2757" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_13"/>
      <geom name="case_end_nx_main_14" class="collision" pos="-0.1525 0.0052 0.276" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_14"/>
      <geom name="case_end_nx_main_15" class="collision" pos="-0.1525 0 0.2762" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_15"/>
      <geom name="case_end_nx_main_16" class="collision" pos="-0.1525 -0.0052 0.276" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_16"/>
      <geom name="case_end_nx_main_17" class="collision" pos="-0.1525 -0.0101 0.2757" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_17"/>
      <geom name="case_end_nx_main_18" class="collision" pos="-0.1525 -0.0151 0.2751" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_18"/>
      <geom name="case_end_nx_main_19" class="collision" pos="-0.1525 -0.0203 0.2743" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_19"/>
      <geom name="case_end_nx_main_20" class="collision" pos="-0.1525 -0.0258 0.2734" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_20"/>
      <geom name="case_end_nx_main_21" class="collision" pos="-0.1525 -0.0316 0.2723" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_21"/>
      <geom name="case_end_nx_main_22" class="collision" pos="-0.1525 -0.038 0.2711" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_22"/>
      <geom name="case_end_nx_main_23" class="collision" pos="-0.1525 -0.0422 0.2697" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_23"/>
      <geom name="case_end_nx_main_24" class="collision" pos="-0.1525 -0.0436 0.2655" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_24"/>
      <geom name="case_end_nx_main_25" class="collision" pos="-0.1525 -0.0448 0.2591" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_25"/>
      <geom name="case_end_nx_main_26" class="collision" pos="-0.1525 -0.0459 0.2533" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_26"/>
      <geom name="case_end_nx_main_27" class="collision" pos="-0.1525 -0.0468 0.2478" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_27"/>
      <geom name="case_end_nx_main_28" class="collision" pos="-0.1525 -0.0476 0.2426" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_28"/>
      <geom name="case_end_nx_main_29" class="collision" pos="-0.1525 -0.0482 0.2376" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_29"/>
      <geom name="case_end_nx_main_30" class="collision" pos="-0.1525 -0.0485 0.2327" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_30"/>
      <geom name="case_end_nx_main_31" class="collision" pos="-0.1525 -0.0487 0.2275" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_31"/>
      <geom name="case_end_nx_main_32" class="collision" pos="-0.1525 -0.0485 0.2223" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_32"/>
      <geom name="case_end_nx_main_33" class="collision" pos="-0.1525 -0.0482 0.2174" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_33"/>
      <geom name="case_end_nx_main_34" class="collision" pos="-0.1525 -0.0476 0.2124" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_34"/>
      <geom name="case_end_nx_main_35" class="collision" pos="-0.1525 -0.0468 0.2072" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_35"/>
      <geom name="case_end_nx_main_36" class="collision" pos="-0.1525 -0.0459 0.2017" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_36"/>
      <geom name="case_end_nx_main_37" class="collision" pos="-0.1525 -0.0448 0.1959" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_37"/>
      <geom name="case_end_nx_main_38" class="collision" pos="-0.1525 -0.0436 0.1895" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_38"/>
      <geom name="case_end_nx_main_39" class="collision" pos="-0.1525 -0.0422 0.1853" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_39"/>
      <geom name="case_end_nx_main_40" class="collision" pos="-0.1525 -0.038 0.1839" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_40"/>
      <geom name="case_end_nx_main_41" class="collision" pos="-0.1525 -0.0316 0.1827" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_41"/>
      <geom name="case_end_nx_main_42" class="collision" pos="-0.1525 -0.0258 0.1816" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_42"/>
      <geom name="case_end_nx_main_43" class="collision" pos="-0.1525 -0.0203 0.1807" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_43"/>
      <geom name="case_end_nx_main_44" class="collision" pos="-0.1525 -0.0151 0.1799" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_44"/>
      <geom name="case_end_nx_main_45" class="collision" pos="-0.1525 -0.0101 0.1793" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_45"/>
      <geom name="case_end_nx_main_46" class="collision" pos="-0.1525 -0.0052 0.179" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_46"/>
      <geom name="case_end_nx_main_47" class="collision" pos="-0.1525 0 0.1788" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_47"/>
      <geom name="case_end_nx_main_48" class="collision" pos="-0.1525 0.0052 0.179" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_48"/>
      <geom name="case_end_nx_main_49" class="collision" pos="-0.1525 0.0101 0.1793" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_49"/>
      <geom name="case_end_nx_main_50" class="collision" pos="-0.1525 0.0151 0.1799" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_50"/>
      <geom name="case_end_nx_main_51" class="collision" pos="-0.1525 0.0203 0.1807" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_51"/>
      <geom name="case_end_nx_main_52" class="collision" pos="-0.1525 0.0258 0.1816" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_52"/>
      <geom name="case_end_nx_main_53" class="collision" pos="-0.1525 0.0316 0.1827" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_53"/>
      <geom name="case_end_nx_main_54" class="collision" pos="-0.1525 0.038 0.1839" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_54"/>
      <geom name="case_end_nx_main_55" class="collision" pos="-0.1525 0.0422 0.1853" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_55"/>
      <geom name="case_end_nx_main_56" class="collision" pos="-0.1525 0.0436 0.1895" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_56"/>
      <geom name="case_end_nx_main_57" class="collision" pos="-0.1525 0.0448 0.1959" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_57"/>
      <geom name="case_end_nx_main_58" class="collision" pos="-0.1525 0.0459 0.2017" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_58"/>
      <geom name="case_end_nx_main_59" class="collision" pos="-0.1525 0.0468 0.2072" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_59"/>
      <geom name="case_end_nx_main_60" class="collision" pos="-0.1525 0.0476 0.2124" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_60"/>
      <geom name="case_end_nx_main_61" class="collision" pos="-0.1525 0.0482 0.2174" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_61"/>
      <geom name="case_end_nx_main_62" class="collision" pos="-0.1525 0.0485 0.2223" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_62"/>
      <geom name="case_end_nx_main_63" class="collision" pos="-0.1525 0.0487 0.2275" quat="1 0 0 0" type="mesh" mesh="case_end_nx_main_63"/>
      <geom name="case_end_nx_ny" class="collision" size="0.0125 0.02375 0.1625" pos="-0.1525 -0.08125 0.15" type="box"/>
      <geom name="case_end_nx_py" class="collision" size="0.0125 0.02375 0.1625" pos="-0.1525 0.08125 0.15" type="box"/>
      <geom name="case_end_nx_low" class="collision" size="0.0125 0.0575 0.03375" pos="-0.1525 0 0.02125" type="box"/>
      <geom name="case_end_nx_high" class="collision" size="0.0125 0.0575 0.01375" pos="-0.1525 0 0.29875" type="box"/>
      <geom name="case_side_ny_front" class="collision" size="0.0105 0.0125 0.15" pos="-0.1295 -0.0925 0.1625" type="box"/>
      <geom name="case_side_ny_rear" class="collision" size="0.0805 0.0125 0.15" pos="0.0595 -0.0925 0.1625" type="box"/>
      <geom name="case_side_ny_sill" class="collision" size="0.049 0.0125 0.01125" pos="-0.07 -0.0925 0.02375" type="box"/>
      <geom name="case_side_ny_lintel" class="collision" size="0.049 0.0125 0.07125" pos="-0.07 -0.0925 0.24125" type="box"/>
      <geom name="case_side_py_front" class="collision" size="0.0105 0.0125 0.15" pos="-0.1295 0.0925 0.1625" type="box"/>
      <geom name="case_side_py_rear" class="collision" size="0.0805 0.0125 0.15" pos="0.0595 0.0925 0.1625" type="box"/>
      <geom name="case_side_py_sill" class="collision" size="0.049 0.0125 0.01125" pos="-0.07 0.0925 0.02375" type="box"/>
      <geom name="case_side_py_lintel" class="collision" size="0.049 0.0125 0.07125" pos="-0.07 0.0925 0.24125" type="box"/>
    </body>
    <body name="mainshaft" pos="0.08 0 0.2375" quat="0.707107 0 0.707107 0">
      <inertial pos="0 0 -0.0334139" mass="14.0241" diaginertia="0.0713564 0.0713564 0.0193406"/>
      <joint name="mainshaft_free" type="free"/>
      <geom name="mainshaft_visual" class="visual" type="mesh" material="mainshaft" mesh="mainshaft_visual"/>
      <geom name="mainshaft_core" class="collision" type="mesh" mesh="mainshaft_core"/>
      <geom name="mainshaft_synchro_34_front" class="collision" pos="0 0 -0.141" quat="1 0 0 0" type="mesh" mesh="mainshaft_synchro_34_front"/>
      <geom name="mainshaft_collar_34" class="collision" pos="0 0 -0.122" quat="1 0 0 0" type="mesh" mesh="mainshaft_collar_34"/>
      <geom name="mainshaft_synchro_34_rear" class="collision" pos="0 0 -0.103" quat="1 0 0 0" type="mesh" mesh="mainshaft_synchro_34_rear"/>
      <geom name="mainshaft_gear_3rd" class="collision" pos="0 0 -0.0865" quat="1 0 0 0" type="mesh" mesh="mainshaft_gear_3rd"/>
      <geom name="mainshaft_gear_2nd" class="collision" pos="0 0 -0.0615" quat="1 0 0 0" type="mesh" mesh="mainshaft_gear_2nd"/>
      <geom name="mainshaft_synchro_12_front" class="collision" pos="0 0 -0.045" quat="1 0 0 0" type="mesh" mesh="mainshaft_synchro_12_front"/>
      <geom name="mainshaft_gear_reverse" class="collision" pos="0 0 -0.0285" quat="1 0 0 0" type="mesh" mesh="mainshaft_gear_reverse"/>
      <geom name="mainshaft_collar_12" class="collision" pos="0 0 -0.001" quat="1 0 0 0" type="mesh" mesh="mainshaft_collar_12"/>
      <geom name="mainshaft_synchro_12_rear" class="collision" pos="0 0 0.018" quat="1 0 0 0" type="mesh" mesh="mainshaft_synchro_12_rear"/>
      <geom name="mainshaft_gear_1st" class="collision" pos="0 0 0.0345" quat="1 0 0 0" type="mesh" mesh="mainshaft_gear_1st"/>
    </body>
  </worldbody>

  <keyframe>
    <key name="start"/>
    <key name="goal" qpos="0 0 0.5 1 0 0 0"/>
  </keyframe>
</mujoco>
