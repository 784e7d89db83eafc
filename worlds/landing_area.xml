<!--
  Landing area: open grass for landing-spot selection (docs/landing.md). The
  area's content, about 120 m x 120 m of lawns, gravel paths, buildings,
  trees, fences and cars, is not in this file: the scenario's `layout:` block
  draws it per seed (sim/layout.h, Rng(seed, "world.layout")) and `crowd:`
  adds the people, so every seed is a different area. Standalone-loadable.

  - Ground: the grass of open_field.xml (checker of two greens with random
    earth-coloured marks), at 0.125 m marks: texture for image registration
    from 40 m down to the last metres of a descent.
  - Colour rule as open_field.xml: no saturated orange anywhere.
  - Depth range: statistic extent 100 m, so znear 0.1 m and zfar 1200 m.
  - Infrared: apparent temperatures in kelvin in <custom> ("ir:<material>",
    "ir:sky"); the generated actors carry their own ("ir:geom:<actor>/geom").
-->
<mujoco model="landing_area">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002" gravity="0 0 -9.81" density="0" viscosity="0"/>
  <statistic extent="100" center="0 0 20"/>

  <visual>
    <map znear="0.001" zfar="12" fogstart="3" fogend="12" haze="0.4"/>
    <headlight ambient="0.30 0.30 0.30" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <quality shadowsize="4096"/>
    <rgba haze="0.80 0.85 0.90 1" fog="0.78 0.83 0.88 1"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.38 0.56 0.82"
             rgb2="0.86 0.89 0.93" width="512" height="3072"/>
    <!-- One texel is 0.125 m (open_field.xml's grass is 0.5 m): about 1.7 px
         from 30 m, and still texture for registration when the vehicle is
         down to a few metres during its descent. -->
    <texture name="grass" type="2d" builtin="checker" rgb1="0.30 0.42 0.22"
             rgb2="0.34 0.44 0.26" mark="random" random="0.18" markrgb="0.42 0.41 0.33"
             width="512" height="512"/>

    <material name="ground" texture="grass" texuniform="true" texrepeat="0.015625 0.015625"
              specular="0.05" shininess="0.05" reflectance="0"/>
  </asset>

  <!-- Apparent temperatures (K) for the IR mode: see the header comment. -->
  <custom>
    <numeric name="ir:sky" data="230"/>           <!-- clear sky, LWIR: far below ambient -->
    <numeric name="ir:ground" data="292"/>        <!-- grass in sun -->
  </custom>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 200" dir="-0.35 -0.25 -0.9"
           diffuse="0.75 0.74 0.72" specular="0.2 0.2 0.2" castshadow="false"/>
    <!-- Beyond the structures, out to the far plane, so the horizon is ground and fog. -->
    <!-- Grid spacing 100 m: MuJoCo draws a plane as a grid of lit quads; under a
         directional sun a coarse grid looks the same and renders several times faster. -->
    <geom name="ground" type="plane" size="1500 1500 100" material="ground"/>

  </worldbody>
</mujoco>
