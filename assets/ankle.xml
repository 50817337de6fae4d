<!--
  The ankle joint of the XoR exoskeleton with its pneumatic-electric hybrid actuator
  (Matsubara, Noda, Hyon, Morimoto, Humanoids 2011, Fig. 2 and Table I).

  Physics: one hinge (theta = 0 hanging at rest), a link of mass m = 1 whose centre of
  mass is s = 0.25 below the axis and whose inertia about the axis is I = 1
  (I_com = I - m s^2 = 0.9375), viscous friction mu = 0.001 (eqs. 6, 7).
  Three actuators of MuJoCo's user types, computed by the callbacks in
  model/actuator_callbacks.cpp; the parameter slots are listed in model/mjcf_layout.h:
    valve1, valve2  user="1"  dynprm  = Lp Rp                                   (eq. 1)
                              gainprm = alpha beta keps L0 slack_law slack_width (eq. 2)
                              biasprm = gamma
                              gear    = +r / -r: the pulley radius and side     (eq. 3)
    motor           user="2"  dynprm  = Lm Rm vc                                (eq. 4)
                              gainprm = ki                                      (eq. 5)
  slack_law 0 is the paper's hard string flag, 1 a logistic of width slack_width.
  Everything else (pulley, muscles, strings, shank, foot) is for display: no contacts,
  and the link's inertia is given explicitly, so geoms add no mass.
-->
<mujoco model="hybrid_ankle">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.01" integrator="Euler" gravity="0 0 -9.81"/>
  <size nuser_actuator="1"/>

  <visual>
    <global offwidth="1920" offheight="1080" azimuth="90" elevation="-5"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
    <quality shadowsize="2048"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.93 0.94 0.96" rgb2="0.80 0.83 0.88" width="256" height="256"/>
    <material name="frame" rgba="0.55 0.57 0.60 1"/>
    <material name="shank" rgba="0.85 0.72 0.60 1"/>
    <material name="link" rgba="0.15 0.35 0.80 1"/>
    <material name="pulley" rgba="0.30 0.30 0.32 0.55"/>
    <material name="muscle" rgba="0.85 0.45 0.15 1"/>
    <material name="motor" rgba="0.20 0.65 0.35 1"/>
    <material name="target" rgba="0.90 0.10 0.10 0.6"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0"/>
    <site size="0.015" rgba="0.2 0.2 0.2 1"/>
    <tendon width="0.008" rgba="0.1 0.1 0.1 1"/>
  </default>

  <worldbody>
    <light name="key" pos="-1.5 -2.5 3" dir="0.4 0.7 -0.6" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <camera name="side" pos="0 -4.2 0.15" xyaxes="1 0 0 0 0 1" fovy="45"/>

    <!-- Exoskeleton frame on the shank: the muscles hang from its cross bar. -->
    <geom name="shank" type="capsule" fromto="0 0.12 0.05 0 0.12 1.25" size="0.09" material="shank"/>
    <geom name="crossbar" type="box" pos="0 0.06 1.25" size="0.62 0.03 0.03" material="frame"/>
    <geom name="motor_housing" type="cylinder" pos="0 0.16 0" zaxis="0 1 0" size="0.13 0.06" material="motor"/>

    <!-- Pneumatic artificial muscles (display): muscle 1 on +x pulls theta up. -->
    <geom name="muscle1" type="capsule" fromto="0.5 0 1.2 0.5 0 0.45" size="0.055" material="muscle"/>
    <geom name="muscle2" type="capsule" fromto="-0.5 0 1.2 -0.5 0 0.45" size="0.055" material="muscle"/>
    <site name="muscle1_end" pos="0.5 0 0.40"/>
    <site name="muscle2_end" pos="-0.5 0 0.40"/>
    <site name="pulley_side1" pos="0.7 0 0"/>
    <site name="pulley_side2" pos="-0.7 0 0"/>

    <!-- Target marker at theta = 0 (the paper's x_des). -->
    <geom name="target" type="cylinder" fromto="0 -0.03 -0.56 0 -0.03 -0.64" size="0.05" material="target"/>

    <body name="link" pos="0 0 0">
      <joint name="ankle" type="hinge" axis="0 -1 0" damping="0.001"/>
      <inertial pos="0 0 -0.25" mass="1" diaginertia="0.9375 0.9375 0.9375"/>
      <geom name="pulley" type="cylinder" zaxis="0 1 0" size="0.5 0.015" material="pulley"/>
      <geom name="pulley_spoke" type="box" pos="0 -0.02 0.25" size="0.02 0.005 0.25" material="frame"/>
      <geom name="link" type="capsule" fromto="0 -0.04 0 0 -0.04 -0.6" size="0.045" material="link"/>
      <geom name="foot" type="box" pos="0.12 -0.04 -0.66" size="0.24 0.07 0.05" material="link"/>
      <site name="string1_anchor" pos="0.354 0 -0.354"/>
      <site name="string2_anchor" pos="-0.354 0 -0.354"/>
    </body>
  </worldbody>

  <!-- The strings from the muscles around the pulley: display only (no stiffness). -->
  <tendon>
    <spatial name="string1">
      <site site="muscle1_end"/>
      <geom geom="pulley" sidesite="pulley_side1"/>
      <site site="string1_anchor"/>
    </spatial>
    <spatial name="string2">
      <site site="muscle2_end"/>
      <geom geom="pulley" sidesite="pulley_side2"/>
      <site site="string2_anchor"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="valve1" joint="ankle" gear="0.5" user="1"
             ctrllimited="true" ctrlrange="0 1"
             dyntype="user" dynprm="1.0 1.0"
             gaintype="user" gainprm="100.0 1.0 0.5 0.5 0 0.01"
             biastype="user" biasprm="0.0"/>
    <general name="valve2" joint="ankle" gear="-0.5" user="1"
             ctrllimited="true" ctrlrange="0 1"
             dyntype="user" dynprm="1.0 1.0"
             gaintype="user" gainprm="100.0 1.0 0.5 0.5 0 0.01"
             biastype="user" biasprm="0.0"/>
    <general name="motor" joint="ankle" gear="1" user="2"
             ctrllimited="true" ctrlrange="-1 1"
             dyntype="user" dynprm="0.01 1.0 0.01"
             gaintype="user" gainprm="2.0"
             biastype="user" biasprm="0"/>
  </actuator>
</mujoco>
