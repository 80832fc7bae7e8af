<?xml version="1.0" encoding="UTF-8"?>
<commonRoad commonRoadVersion="2017a" benchmarkID="ZAM_Bad-1_1_T-1" date="2026-12-24" author="gdch" affiliation="gdch" source="hand-written" timeStepSize="0.1">
  <lanelet id="1">
    <leftBound><point><x>0</x><y>1.75</y></point><point><x>50</x><y>1.75</y></point></leftBound>
    <rightBound><point><x>0</x><y>-1.75</y></point><point><x>50</x><y>-1.75</y></point></rightBound>
    <laneletType>urban</laneletType>
  </lanelet>
  <dynamicObstacle id="7">
    <type>car</type>
    <shape><rectangle><length>4.5</length><width>1.8</width></rectangle></shape>
    <initialState><position><point><x>5</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>8</exact></velocity></initialState>
    <trajectory>
      <state><position><point><x>5.8</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>1</exact></time><velocity><exact>8</exact></velocity></state>
    </trajectory>
  </dynamicObstacle>
</commonRoad>
