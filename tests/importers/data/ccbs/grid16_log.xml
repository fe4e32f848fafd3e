<?xml version="1.0" ?>
<root>
    <agent start_i="0" start_j="0" goal_i="0" goal_j="4"/>
    <agent start_i="3" start_j="0" goal_i="3" goal_j="4"/>
    <log>
        <summary time="0.00017352000000000001" flowtime="10.208203932499369" makespan="5.2360679774997898"/>
        <agent number="0">
            <path duration="4.9721359549995796">
                <section number="0" start_i="0" start_j="0" goal_i="1" goal_j="2" duration="2.2360679774997898"/>
                <section number="1" start_i="1" start_j="2" goal_i="1" goal_j="2" duration="0.5"/>
                <section number="2" start_i="1" start_j="2" goal_i="0" goal_j="4" duration="2.2360679774997898"/>
            </path>
        </agent>
        <agent number="1">
            <path duration="5.2360679774997898">
                <section number="0" start_i="3" start_j="0" goal_i="2" goal_j="2" duration="2.2360679774997898"/>
                <section number="1" start_i="2" start_j="2" goal_i="3" goal_j="2" duration="1"/>
                <section number="2" start_i="3" start_j="2" goal_i="3" goal_j="3" duration="1"/>
                <section number="3" start_i="3" start_j="3" goal_i="3" goal_j="4" duration="1"/>
            </path>
        </agent>
    </log>
</root>
