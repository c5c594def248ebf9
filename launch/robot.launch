<!-- One robot: robot_agent in the robot's namespace with its config (docs/deploy.md).
     roslaunch iq_coalition robot.launch robot:=r1 config:=/usr/share/iq_coalition/config/robots/follower.yaml \
       task_args:="(robot_agent task options, see its help)"
     The master is the one of ROS_MASTER_URI (the sim host's in a simulated run); set ROS_IP to
     this host's address. LCM crosses hosts by multicast with ttl=1 (one subnet). -->
<launch>
  <arg name="robot" doc="robot id: the node's namespace and its LCM name"/>
  <arg name="config" default="$(find iq_coalition)/config/robots/follower.yaml" doc="robot config YAML"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=1" doc="LCM URL shared by every robot"/>
  <arg name="task_args" default="" doc="the task from the command line (--task-id ID --ms-class C --goal X Y), or --auction"/>
  <arg name="extra_args" default="" doc="further robot_agent options (--start-yaw-deg, --v-max, ...)"/>
  <arg name="use_sim_time" default="true" doc="false on a real robot"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <group ns="$(arg robot)">
    <node pkg="iq_coalition" type="robot_agent" name="robot_agent" output="screen" required="true"
          args="--config $(arg config) --id $(arg robot) --lcm-url $(arg lcm_url) $(arg task_args) $(arg extra_args)"/>
  </group>
</launch>
