<?xml version="1.0" ?>
<root>
    <agent start_id="0" goal_id="1"/>
    <agent start_id="2" goal_id="3"/>
</root>
