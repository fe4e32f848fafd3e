<?xml version="1.0" ?>
<root>
    <agent start_i="3" start_j="0" goal_i="3" goal_j="4"/>
    <agent start_i="2" start_j="0" goal_i="2" goal_j="3"/>
    <agent start_i="0" start_j="0" goal_i="0" goal_j="3"/>
    <agent start_i="0" start_j="4" goal_i="0" goal_j="4"/>
    <log>
        <summary time="0.00012081" flowtime="12.5" makespan="5"/>
        <agent number="0">
            <path duration="4">
                <section number="0" start_i="3" start_j="0" goal_i="3" goal_j="1" duration="1"/>
                <section number="1" start_i="3" start_j="1" goal_i="3" goal_j="2" duration="1"/>
                <section number="2" start_i="3" start_j="2" goal_i="3" goal_j="3" duration="1"/>
                <section number="3" start_i="3" start_j="3" goal_i="3" goal_j="4" duration="1"/>
            </path>
        </agent>
        <agent number="1">
            <path duration="3.5">
                <section number="0" start_i="2" start_j="0" goal_i="2" goal_j="1" duration="1"/>
                <section number="1" start_i="2" start_j="1" goal_i="2" goal_j="1" duration="0.5"/>
                <section number="2" start_i="2" start_j="1" goal_i="2" goal_j="2" duration="1"/>
                <section number="3" start_i="2" start_j="2" goal_i="2" goal_j="3" duration="1"/>
            </path>
        </agent>
        <agent number="2">
            <path duration="5">
                <section number="0" start_i="0" start_j="0" goal_i="0" goal_j="0" duration="2"/>
                <section number="1" start_i="0" start_j="0" goal_i="0" goal_j="1" duration="1"/>
                <section number="2" start_i="0" start_j="1" goal_i="0" goal_j="2" duration="1"/>
                <section number="3" start_i="0" start_j="2" goal_i="0" goal_j="3" duration="1"/>
            </path>
        </agent>
        <agent number="3">
            <path duration="0"/>
        </agent>
    </log>
</root>
