<!--
  Quadrotor vehicle template (X configuration, about 1.3 kg, 450 mm frame).

  Not loadable on its own: sim/src/mjcf_composer.cc substitutes the
  placeholders below and pastes the sections inside <mujoco> into the composed
  scenario, once per vehicle.

    {{name}}           vehicle name; every element name is prefixed "{{name}}/"
    {{pos}} {{quat}}   start pose of the root body (world frame, MuJoCo w x y z)
    {{livery}}         rgba of arms and rotor discs (the leader's colour)
    {{mass}}           QuadrotorParams::mass_kg
    {{inertia}}        "ixx iyy izz" from QuadrotorParams
    {{rx}} {{ry}}      rotor axis offsets, arm_m / sqrt(2)
    {{rotor_radius}}   QuadrotorParams::rotor_radius_m
    {{thrust_max}} {{motor_tau}} {{k}}   rotor limits, lag and yaw coefficient
    {{cameras}}        <camera> elements of the vehicle's CameraMounts
    {{airframe}}       the body of the vehicle's airframe (VehicleSpec::airframe), else empty
    {{collision_group}}   geom group of the colliding geoms: 0, or 3 (not drawn) with an airframe
    {{visual_begin}} ... {{visual_end}}   around what an airframe replaces (the
                       visual-only geoms and their temperatures); dropped with an airframe

  Body frame: x forward, y left, z up; origin at the centre of mass. Rotors
  0..3 are front-left, rear-left, rear-right, front-right (quadrotor.h). The
  explicit <inertial> makes the compiled mass and inertia equal to the
  autopilot's nominal QuadrotorParams; the geoms are for looks and contact only.
  Only the body shell and the landing skids collide (contype/conaffinity 1).
  sim::World binds by name to the body {{name}}/base, its free joint
  {{name}}/root and the actuators {{name}}/motor0..3; keep those names.

  Infrared: apparent temperatures in kelvin for the renderer's IR mode
  (render::IrOptions) in <custom>, pasted per vehicle like every section, so
  the names carry the {{name}}/ prefix: "ir:{{name}}/<material>" for every geom
  with that material, "ir:geom:{{name}}/<geom>" for one geom (overrides its
  material). Motors run hottest, then the battery; the rest sits a little
  above ambient from the electronics and the sun.
-->
<mujoco>
  <asset>
    <material name="{{name}}/livery" rgba="{{livery}}" specular="0.3" shininess="0.4"/>
    <material name="{{name}}/shell" rgba="0.93 0.93 0.95 1" specular="0.5" shininess="0.6"/>
    <material name="{{name}}/frame" rgba="0.10 0.10 0.12 1" specular="0.2" shininess="0.3"/>
    <material name="{{name}}/metal" rgba="0.35 0.36 0.38 1" specular="0.6" shininess="0.7"/>
  </asset>

  <custom>
    <numeric name="ir:{{name}}/frame" data="300"/>    <!-- hull, struts, skids -->
    <numeric name="ir:{{name}}/shell" data="298"/>    <!-- canopy -->
    <numeric name="ir:{{name}}/metal" data="335"/>    <!-- motors -->
    <numeric name="ir:{{name}}/livery" data="300"/>   <!-- arms, rotor discs -->
    {{visual_begin}}
    <numeric name="ir:geom:{{name}}/battery" data="315"/>  <!-- metal, but cooler than the motors -->
    <numeric name="ir:geom:{{name}}/light_port" data="310"/>  <!-- LEDs -->
    <numeric name="ir:geom:{{name}}/light_starboard" data="310"/>
    {{visual_end}}
  </custom>

  <worldbody>
    <body name="{{name}}/base" pos="{{pos}}" quat="{{quat}}">
      <freejoint name="{{name}}/root"/>
      <inertial pos="0 0 0" mass="{{mass}}" diaginertia="{{inertia}}"/>

      <!-- Central body: dark frame box, white canopy, battery underneath. -->
      <geom name="{{name}}/hull" type="box" size="0.09 0.06 0.03" material="{{name}}/frame"
            group="{{collision_group}}"/>
      {{visual_begin}}
      <geom name="{{name}}/canopy" type="ellipsoid" size="0.075 0.05 0.03" pos="0.005 0 0.03"
            material="{{name}}/shell" contype="0" conaffinity="0"/>
      <geom name="{{name}}/battery" type="box" size="0.07 0.035 0.018" pos="0 0 -0.045"
            material="{{name}}/metal" contype="0" conaffinity="0"/>
      <!-- Navigation lights: red on the left (port), green on the right. -->
      <geom name="{{name}}/light_port" type="sphere" size="0.012" pos="0.09 0.045 0.0"
            rgba="0.85 0.05 0.05 1" contype="0" conaffinity="0"/>
      <geom name="{{name}}/light_starboard" type="sphere" size="0.012" pos="0.09 -0.045 0.0"
            rgba="0.05 0.75 0.15 1" contype="0" conaffinity="0"/>

      <!-- Arms, motors and rotor discs (spinning propellers drawn as discs). -->
      <geom name="{{name}}/arm0" type="capsule" size="0.012" fromto="0 0 0.01 {{rx}} {{ry}} 0.01"
            material="{{name}}/livery" contype="0" conaffinity="0"/>
      <geom name="{{name}}/arm1" type="capsule" size="0.012" fromto="0 0 0.01 -{{rx}} {{ry}} 0.01"
            material="{{name}}/livery" contype="0" conaffinity="0"/>
      <geom name="{{name}}/arm2" type="capsule" size="0.012" fromto="0 0 0.01 -{{rx}} -{{ry}} 0.01"
            material="{{name}}/livery" contype="0" conaffinity="0"/>
      <geom name="{{name}}/arm3" type="capsule" size="0.012" fromto="0 0 0.01 {{rx}} -{{ry}} 0.01"
            material="{{name}}/livery" contype="0" conaffinity="0"/>
      <geom name="{{name}}/motor0" type="cylinder" size="0.02 0.015" pos="{{rx}} {{ry}} 0.025"
            material="{{name}}/metal" contype="0" conaffinity="0"/>
      <geom name="{{name}}/motor1" type="cylinder" size="0.02 0.015" pos="-{{rx}} {{ry}} 0.025"
            material="{{name}}/metal" contype="0" conaffinity="0"/>
      <geom name="{{name}}/motor2" type="cylinder" size="0.02 0.015" pos="-{{rx}} -{{ry}} 0.025"
            material="{{name}}/metal" contype="0" conaffinity="0"/>
      <geom name="{{name}}/motor3" type="cylinder" size="0.02 0.015" pos="{{rx}} -{{ry}} 0.025"
            material="{{name}}/metal" contype="0" conaffinity="0"/>
      <geom name="{{name}}/rotor0" type="cylinder" size="{{rotor_radius}} 0.004"
            pos="{{rx}} {{ry}} 0.045" material="{{name}}/livery" contype="0" conaffinity="0"/>
      <geom name="{{name}}/rotor1" type="cylinder" size="{{rotor_radius}} 0.004"
            pos="-{{rx}} {{ry}} 0.045" material="{{name}}/livery" contype="0" conaffinity="0"/>
      <geom name="{{name}}/rotor2" type="cylinder" size="{{rotor_radius}} 0.004"
            pos="-{{rx}} -{{ry}} 0.045" material="{{name}}/livery" contype="0" conaffinity="0"/>
      <geom name="{{name}}/rotor3" type="cylinder" size="{{rotor_radius}} 0.004"
            pos="{{rx}} -{{ry}} 0.045" material="{{name}}/livery" contype="0" conaffinity="0"/>

      <!-- Landing gear: four struts and two skids, the only parts meant to touch down. -->
      <geom name="{{name}}/strut0" type="capsule" size="0.007" fromto="0.06 0.05 -0.03 0.08 0.11 -0.16"
            material="{{name}}/frame" contype="0" conaffinity="0"/>
      <geom name="{{name}}/strut1" type="capsule" size="0.007" fromto="-0.06 0.05 -0.03 -0.08 0.11 -0.16"
            material="{{name}}/frame" contype="0" conaffinity="0"/>
      <geom name="{{name}}/strut2" type="capsule" size="0.007" fromto="-0.06 -0.05 -0.03 -0.08 -0.11 -0.16"
            material="{{name}}/frame" contype="0" conaffinity="0"/>
      <geom name="{{name}}/strut3" type="capsule" size="0.007" fromto="0.06 -0.05 -0.03 0.08 -0.11 -0.16"
            material="{{name}}/frame" contype="0" conaffinity="0"/>
      {{visual_end}}
      <geom name="{{name}}/skid_left" type="capsule" size="0.009" fromto="0.14 0.11 -0.16 -0.14 0.11 -0.16"
            material="{{name}}/frame" group="{{collision_group}}"/>
      <geom name="{{name}}/skid_right" type="capsule" size="0.009" fromto="0.14 -0.11 -0.16 -0.14 -0.11 -0.16"
            material="{{name}}/frame" group="{{collision_group}}"/>

      <!-- Thrust application points at the rotor hubs (invisible: group 4, alpha 0). -->
      <site name="{{name}}/thrust0" pos="{{rx}} {{ry}} 0.045" size="0.01" group="4" rgba="0 0 0 0"/>
      <site name="{{name}}/thrust1" pos="-{{rx}} {{ry}} 0.045" size="0.01" group="4" rgba="0 0 0 0"/>
      <site name="{{name}}/thrust2" pos="-{{rx}} -{{ry}} 0.045" size="0.01" group="4" rgba="0 0 0 0"/>
      <site name="{{name}}/thrust3" pos="{{rx}} -{{ry}} 0.045" size="0.01" group="4" rgba="0 0 0 0"/>

      {{airframe}}
      {{cameras}}
    </body>
  </worldbody>

  <!--
    One actuator per rotor: thrust along the site's +z plus the reaction torque
    ±k·T about it (signs as kRotorYawSign in quadrotor.h). The activation filter
    (act_dot = (ctrl - act) / motor_tau) is the motor lag; ctrlrange clamps the
    command to [0, thrust_max], so the lagged thrust stays inside it too.
  -->
  <actuator>
    <general name="{{name}}/motor0" site="{{name}}/thrust0" gear="0 0 1 0 0 {{k}}"
             dyntype="filter" dynprm="{{motor_tau}}" gainprm="1"
             ctrllimited="true" ctrlrange="0 {{thrust_max}}"/>
    <general name="{{name}}/motor1" site="{{name}}/thrust1" gear="0 0 1 0 0 -{{k}}"
             dyntype="filter" dynprm="{{motor_tau}}" gainprm="1"
             ctrllimited="true" ctrlrange="0 {{thrust_max}}"/>
    <general name="{{name}}/motor2" site="{{name}}/thrust2" gear="0 0 1 0 0 {{k}}"
             dyntype="filter" dynprm="{{motor_tau}}" gainprm="1"
             ctrllimited="true" ctrlrange="0 {{thrust_max}}"/>
    <general name="{{name}}/motor3" site="{{name}}/thrust3" gear="0 0 1 0 0 -{{k}}"
             dyntype="filter" dynprm="{{motor_tau}}" gainprm="1"
             ctrllimited="true" ctrlrange="0 {{thrust_max}}"/>
  </actuator>
</mujoco>
