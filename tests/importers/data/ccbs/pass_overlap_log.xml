<?xml version="1.0" ?>
<root>
    <agent start_id="0" goal_id="1"/>
    <agent start_id="2" goal_id="3"/>
    <log>
        <summary time="0.000041" flowtime="20" makespan="10"/>
        <agent number="0">
            <path duration="10">
                <section number="0" start_i="0" start_j="0" goal_i="10" goal_j="0" duration="10"/>
            </path>
        </agent>
        <agent number="1">
            <path duration="10">
                <section number="0" start_i="10" start_j="0.49999999974999998" goal_i="0" goal_j="0.49999999974999998" duration="10"/>
            </path>
        </agent>
    </log>
</root>
