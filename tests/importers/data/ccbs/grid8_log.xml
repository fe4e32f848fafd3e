<?xml version="1.0" ?>
<root>
    <agent start_i="0" start_j="0" goal_i="3" goal_j="2"/>
    <agent start_i="0" start_j="3" goal_i="2" goal_j="3"/>
    <agent start_i="0" start_j="1" goal_i="0" goal_j="2"/>
    <agent start_i="3" start_j="3" goal_i="3" goal_j="3"/>
    <log>
        <summary time="0.00021873000000000001" flowtime="7.8284271247461898" makespan="3.8284271247461898"/>
        <agent number="0">
            <path duration="3.8284271247461898">
                <section number="0" start_i="0" start_j="0" goal_i="1" goal_j="1" duration="1.4142135623730951"/>
                <section number="1" start_i="1" start_j="1" goal_i="2" goal_j="1" duration="1"/>
                <section number="2" start_i="2" start_j="1" goal_i="3" goal_j="2" duration="1.4142135623730949"/>
            </path>
        </agent>
        <agent number="1">
            <path duration="3">
                <section number="0" start_i="0" start_j="3" goal_i="1" goal_j="3" duration="1"/>
                <section number="1" start_i="1" start_j="3" goal_i="1" goal_j="3" duration="1"/>
                <section number="2" start_i="1" start_j="3" goal_i="2" goal_j="3" duration="1"/>
            </path>
        </agent>
        <agent number="2">
            <path duration="1">
                <section number="0" start_i="0" start_j="1" goal_i="0" goal_j="2" duration="1"/>
            </path>
        </agent>
        <agent number="3">
            <path duration="0"/>
        </agent>
    </log>
</root>
