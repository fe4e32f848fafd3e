<?xml version="1.0" ?>
<root>
    <agent start_i="0" start_j="0" goal_i="0" goal_j="5"/>
    <agent start_i="3" start_j="5" goal_i="3" goal_j="0"/>
    <log>
        <summary time="0.00031224" flowtime="11.796691275336339" makespan="6.3983456376681693"/>
        <agent number="0">
            <path duration="5.3983456376681693">
                <section number="0" start_i="0" start_j="0" goal_i="1" goal_j="3" duration="3.1622776601683795"/>
                <section number="1" start_i="1" start_j="3" goal_i="0" goal_j="5" duration="2.2360679774997898"/>
            </path>
        </agent>
        <agent number="1">
            <path duration="6.3983456376681693">
                <section number="0" start_i="3" start_j="5" goal_i="2" goal_j="2" duration="3.1622776601683795"/>
                <section number="1" start_i="2" start_j="2" goal_i="2" goal_j="2" duration="1"/>
                <section number="2" start_i="2" start_j="2" goal_i="3" goal_j="0" duration="2.2360679774997898"/>
            </path>
        </agent>
    </log>
</root>
