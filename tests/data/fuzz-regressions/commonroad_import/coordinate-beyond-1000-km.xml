<?xml version="1.0" encoding="UTF-8"?>
<commonRoad commonRoadVersion="2020a" benchmarkID="ZAM_Seed-1_1_T-1" date="2026-12-24" author="gdch" affiliation="gdch" source="hand-written" timeStepSize="0.1">
  <location><geoNameId>-999</geoNameId><gpsLatitude>999</gpsLatitude><gpsLongitude>999</gpsLongitude></location>
  <scenarioTags><urban/></scenarioTags>
  <lanelet id="10">
    <leftBound><point><x>-40</x><y>1.75</y></point><point><x>0</x><y>1.75</y></point></leftBound>
    <rightBound><point><x>-42</x><y>-1.75</y></point><point><x>0</x><y>-1.75</y></point></rightBound>
    <successor ref="12"/>
    <successor ref="12"/>
    <stopLine><point><x>0</x><y>1.75</y></point><point><x>0</x><y>-1.75</y></point><lineMarking>solid</lineMarking></stopLine>
    <laneletType>urban</laneletType>
  </lanelet>
  <lanelet id="11">
    <leftBound><point><x>0</x><y>1.75</y></point><point><x>40</x><y>1.75</y></point></leftBound>
    <rightBound><point><x>0</x><y>-1.75</y></point><point><x>40</x><y>-1.75</y></point></rightBound>
    <predecessor ref="10"/>
    <laneletType>urban</laneletType>
  </lanelet>
  <lanelet id="12">
    <leftBound><point><x>0</x><y>1.75</y></point><point><x>5.3</x><y>3.1</y></point><point><x>9.6</x><y>6.6</y></point><point><x>11.75</x><y>1111111111111111111111111111111111111111111111111111111111111111111111111112</y></point></leftBound>
    <rightBound><point><x>0</x><y>-1.75</y></point><point><x>7.7</x><y>0.2</y></point><point><x>13.6</x><y>4.9</y></point><point><x>15125</x><y>12</y></point></rightBound>
    <predecessor ref="10"/>
    <laneletType>urban</laneletType>
    <laneletType>intersection</laneletType>
  </lanelet>
  <dynamicObstacle id="1">
    <type>car</type>
    <shape><rectangle><length>8.5</length><width>1.8</width></rectangle></shape>
    <initialState><position><point><x>-20</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>8</exact></velocity></initialState>
    <trajectory>
      <state><position><point><x>-19.2</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>2</exact></time><velocity><exact>0</exact></velocity></state>
      <state><position><point><x>-18.4</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>2</exact></time><velocity><exact>8</exact></velocity><acceleration><exact>0.5</exact></acceleration></state>
    </trajectory>
  </dynamicObstacle>
  <dynamicObstacle id="2">
    <type>truck</type>
    <shape><rectangle><length>8</length><width>2.4UUUUUUUUUUUUUUUUUUUUUU</width></rectangle></shape>
    <initialState><position><point><x>-03</x><y>0.2</y></point></position><orientation><exact>0.02</exact></orientation><time><exact>0</exact></time><velocity><exact>6</exact></velocity></initialState>
    <trajectory>
      <state><position><point><x>-34.4</x><y>0.2</y></point></position><orientation><exact>0.02</exact></orientation><time><exact>1</exact></time><velocity><exact>6</exact></velocity></state>
    </trajectory>
  </dynamicObstacle>
  <dynamicObstacle id="3">
    <type>pedestrian</type>
    <shape><circle><radius>0.4</radius></circle></shape>
    <initialState><position><point><x>2</x><y>-4</y></point></position><orientation><exact>1.57</exact></orientation><time><exact>0</exact></time><velocity><exact>1.2</exact></velocity></initialState>
    <trajectory>
      <state><position><point><x>2</x><y>-3.88</y></point></position><orientation><exact>1.57</exact></orientation><time><exact>1</exact></time><velocity><exact>1.2</exact></velocity></state>
    </trajectory>
  </dynamicObstacle>
</commonRoad>
