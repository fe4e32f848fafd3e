<?xml version="1.0" ?>
<root>
    <agent start_id="0" goal_id="2"/>
    <agent start_id="3" goal_id="4"/>
    <agent start_id="2" goal_id="0"/>
    <log>
        <summary time="0.00052117000000000003" flowtime="17.5" makespan="8"/>
        <agent number="0">
            <path duration="7">
                <section number="0" start_i="0.10000000000000001" start_j="0.10000000000000001" goal_i="4.0999999999999996" goal_j="0.10000000000000001" duration="4"/>
                <section number="1" start_i="4.0999999999999996" start_j="0.10000000000000001" goal_i="4.0999999999999996" goal_j="3.1000000000000001" duration="3"/>
            </path>
        </agent>
        <agent number="1">
            <path duration="2.5">
                <section number="0" start_i="0.10000000000000001" start_j="3.1000000000000001" goal_i="2.1000000000000001" goal_j="1.6000000000000001" duration="2.5"/>
            </path>
        </agent>
        <agent number="2">
            <path duration="8">
                <section number="0" start_i="4.0999999999999996" start_j="3.1000000000000001" goal_i="0.10000000000000001" goal_j="3.1000000000000001" duration="4"/>
                <section number="1" start_i="0.10000000000000001" start_j="3.1000000000000001" goal_i="0.10000000000000001" goal_j="3.1000000000000001" duration="1"/>
                <section number="2" start_i="0.10000000000000001" start_j="3.1000000000000001" goal_i="0.10000000000000001" goal_j="0.10000000000000001" duration="3"/>
            </path>
        </agent>
    </log>
</root>
