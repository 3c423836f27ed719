<?xml version="1.0" encoding="UTF-8"?>
<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
 <trajectory uidWell="seed" uidWellbore="seed" uid="seed">
  <nameWell>seed</nameWell>
  <nameWellbore>seed</nameWellbore>
  <name>seed</name>
  <objectGrowing>false</objectGrowing>
  <mdMn uom="m">0.0</mdMn>
  <mdMx uom="m">199.99999699630135</mdMx>
  <dispNsVertSectOrig uom="m">0.0</dispNsVertSectOrig>
  <dispEwVertSectOrig uom="m">0.0</dispEwVertSectOrig>
  <aziRef>true north</aziRef>
  <trajectoryStation uid="stn-1">
   <typeTrajStation>tie in point</typeTrajStation>
   <md uom="m">0.0</md>
   <incl uom="dega">0.0</incl>
   <azi uom="dega">0.0</azi>
  </trajectoryStation>
  <trajectoryStation uid="stn-2">
   <typeTrajStation>unknown</typeTrajStation>
   <md uom="m">49.99999924907534</md>
   <incl uom="dega">0.12999999098884438</incl>
   <azi uom="dega">259.899981391494</azi>
  </trajectoryStation>
  <trajectoryStation uid="stn-3">
   <typeTrajStation>unknown</typeTrajStation>
   <md uom="m">99.99999849815067</md>
   <incl uom="dega">0.2499999980634083</incl>
   <azi uom="dega">275.0599960656875</azi>
  </trajectoryStation>
  <trajectoryStation uid="stn-4">
   <typeTrajStation>unknown</typeTrajStation>
   <md uom="m">150.0000040049315</md>
   <incl uom="dega">0.3600000078834786</incl>
   <azi uom="dega">260.82997994888296</azi>
  </trajectoryStation>
  <trajectoryStation uid="stn-5">
   <typeTrajStation>unknown</typeTrajStation>
   <md uom="m">199.99999699630135</md>
   <incl uom="dega">0.4300000020051476</incl>
   <azi uom="dega">245.21999241216903</azi>
  </trajectoryStation>
  <commonData>
   <sourceName>boresight 0.1.0</sourceName>
   <comments>units=m; tie_in_rows=1</comments>
  </commonData>
 </trajectory>
</trajectorys>
