<!-- The lead vehicle of stop_and_go.yaml: it stops three times in the ego's lane. -->
<routes>
  <vType id="lead_type" accel="2.0" decel="3.0" maxSpeed="11.0" sigma="0"/>
  <vehicle id="lead" type="lead_type" depart="0" departLane="0" departPos="35" departSpeed="8">
    <route edges="E0 E1"/>
    <stop lane="E0_0" endPos="90" duration="4"/>
    <stop lane="E0_0" endPos="165" duration="3"/>
    <stop lane="E1_0" endPos="40" duration="4"/>
  </vehicle>
</routes>
