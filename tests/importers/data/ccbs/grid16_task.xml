<?xml version="1.0" ?>
<root>
    <agent start_i="0" start_j="0" goal_i="0" goal_j="4"/>
    <agent start_i="3" start_j="0" goal_i="3" goal_j="4"/>
</root>
