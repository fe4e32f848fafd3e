<?xml version="1.0" encoding="UTF-8"?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="http://graphml.graphdrawing.org/xmlns http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd">
  <key id="key0" for="node" attr.name="coords" attr.type="string" />
  <key id="key1" for="edge" attr.name="weight" attr.type="double" />
  <graph id="G" edgedefault="directed" parse.nodeids="free" parse.edgeids="canonical" parse.order="nodesfirst">
    <node id="n0">
      <data key="key0">0,0</data>
    </node>
    <node id="n1">
      <data key="key0">10,0</data>
    </node>
    <node id="n2">
      <data key="key0">10,0.49999999975</data>
    </node>
    <node id="n3">
      <data key="key0">0,0.49999999975</data>
    </node>
    <edge id="e0" source="n0" target="n1">
      <data key="key1">10</data>
    </edge>
    <edge id="e1" source="n2" target="n3">
      <data key="key1">10</data>
    </edge>
  </graph>
</graphml>
