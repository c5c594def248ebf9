<!-- The auctioneer (Alg. 11) on the robots' LCM bus (docs/deploy.md).
     roslaunch iq_coalition auctioneer.launch tasks:=/usr/share/iq_coalition/config/tasks/fig7_1_auction.yaml -->
<launch>
  <arg name="tasks" doc="tasks YAML (config/tasks)"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=1" doc="LCM URL shared by every robot"/>
  <arg name="extra_args" default="" doc="further auctioneer options (--method, --bid-time, ...)"/>
  <node pkg="iq_coalition" type="auctioneer" name="auctioneer" output="screen" required="true"
        args="--tasks $(arg tasks) --lcm $(arg lcm_url) $(arg extra_args)"/>
</launch>
