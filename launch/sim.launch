<!-- The simulator: sim_ode with a world, on simulated time (docs/deploy.md).
     roslaunch iq_coalition sim.launch world:=/usr/share/iq_coalition/config/worlds/navigation_clusters.yaml -->
<launch>
  <arg name="world" default="$(find iq_coalition)/config/worlds/navigation_clusters.yaml" doc="world YAML"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=1" doc="LCM URL for ground truth"/>
  <arg name="rate_factor" default="1.0" doc="simulated seconds per wall second"/>
  <arg name="duration" default="0" doc="stop after this many simulated seconds (0: run on)"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="iq_coalition" type="sim_ode" name="sim_ode" output="screen" required="true"
        args="--world $(arg world) --rate-factor $(arg rate_factor) --duration $(arg duration) --lcm-url $(arg lcm_url)"/>
</launch>
