<launch>
  <!-- No remote machine: every driver runs on this host. For drivers on other hosts, copy this
       file and declare them, e.g.
         <machine name="pc2" address="pc2.local" user="ros" env-loader="/opt/skeleton_fusion/env.sh"/>
       then live_rig.launch machines:=YOUR_FILE xtion2_machine:=pc2 -->
</launch>
