<!-- The 7-DOF arm of arm7.xml beside a pillar, for the obstacle task (configs/arm7_obstacle.yaml):
     a capsule of radius 0.06 m standing on the floor in front of the arm. The pillar takes no
     part in the physics (contype 0, like every geom of arm7.xml); the obstacle task reads its
     distance to the arm's links. -->
<mujoco model="arm7_obstacle">
  <include file="arm7.xml"/>
  <worldbody>
    <geom name="pillar" type="capsule" fromto="0.62 -0.22 -0.06 0.62 -0.22 1.2" size="0.06" rgba=".3 .6 .3 1"/>
  </worldbody>
</mujoco>
