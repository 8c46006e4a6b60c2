<!-- A scene whose robot lacks grasp_site: loading must name the missing site. -->
<mujoco model="no_grasp_site">
  <include file="../../../mjcf/terrain.xml"/>
  <include file="jpl_robot_no_grasp_site.xml"/>
</mujoco>
