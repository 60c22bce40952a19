<launch>
  <!-- SACPlanner inference service: loads the model once and answers SacCommand requests. -->
  <arg name="model_path" default="" doc="TorchScript model; empty = the model shipped in sac_inference/models/"/>
  <arg name="card_path" default="" doc="model card; empty = the .json beside the model"/>
  <arg name="service_name" default="~sac_command" doc="service name; the default is private to the node: sac_planner_service/sac_command"/>
  <arg name="torch_threads" default="1" doc="CPU threads for the policy"/>
  <node pkg="hybrid_local_planner" type="sac_service_node" name="sac_planner_service" output="screen" required="true">
    <param name="model_path" value="$(arg model_path)"/>
    <param name="card_path" value="$(arg card_path)"/>
    <param name="service_name" value="$(arg service_name)"/>
    <param name="torch_threads" value="$(arg torch_threads)"/>
  </node>
</launch>
