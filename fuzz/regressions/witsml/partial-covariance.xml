<?xml version="1.0" encoding="UTF-8"?>
<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
 <trajectory uidWell="seed" uidWellbore="seed" uid="seed">
  <nameWell>seed</nameWell>
  <nameWellbore>seed</nameWellbore>
  <name>seed</name>
  <objectGrowing>false</objectGrowing>
  <mdMn uom="ft">0.0</mdMn>
  <mdMx uom="ft">199.99999699630135</mdMx>
  <dispNsVertSectOrig uom="ft">0.0</dispNsVertSectOrig>
  <dispEwVertSectOrig uom="ft">0.0</dispEwVertSectOrig>
  <aziRef>true north</aziRef>
  <trajectoryStation uid="stn-1">
   <typeTrajStation>magnetic multi-shot</typeTrajStation>
   <md uom="ft">5.0</md>
   <incl uom="dega">0.0</incl>
   <azi uom="dega">0.0</azi>
   <magXAxialCorUsed>false</magXAxialCorUsed>
   <sagCorUsed>false</sagCorUsed>
   <magDrlstrCorUsed>false</magDrlstrCorUsed>
   <MSACorUsed>false</MSACorUsed>
   <gravTotalFieldReference uom="gn">1.0</gravTotalFieldReference>
   <magTotalFieldReference uom="nT">50000.0</magTotalFieldReference>
   <magDipAngleReference uom="dega">65.0</magDipAngleReference>
   <rawData>
    <gravTran1Raw uom="gn">0.01</gravTran1Raw>
   </rawData>
   <valid>
    <magTotalFieldCalc uom="nT">1.5</magTotalFieldCalc>
    <magDipAngleCalc uom="dega">1.5</magDipAngleCalc>
    <gravTotalFieldCalc uom="gn">1.5</gravTotalFieldCalc>
   </valid>
   <matrixCov>
    <varianceNN uom="ft2">1.5</varianceNN>
    <varianceNE uom="ft2">1.5</varianceNE>
 arianceEVert>
    <varianceVertVert uom="ft2">1.5</varianceVertVert>
   </matrixCov>
   <commonData>
    <comments>qc: G;B</comments>
   </commonData>
  </trajectoryStation>
  <trajectoryStation uid="stn-4">
   <typeTrajStation>magnetic multi-技技技技技技技技技技技技技技技技技技技技技技技技技技技技技shot</typeTrajStation>
   <md uom="ft">150.0000040049315</md>
   <incl uom="dega">0.3600000078834786</incl>
   <azi uom="dega">260.82997994888296</azi>
   <magXAxialCorUsed>false</magXAxialCorUsed>
   <sagCorUsed>false</sagCorUsed>
   <magDrlstrCorUsed>false</magDrlstrCorUsed>
   <MSACorUsed>false</MSACorUsed>
   <gravTotalFieldReference uom="gn">1.0</gravTotalFieldReference>
   <magTotalFieldReference uom="nT">50000.0</magTotalFieldReference>
   <magDipAngleReference uom="dega">65.0</magDipAngleReference>
   <rawData>
    <gravTran1Raw uom="gn">0.01</gravTran1Raw>
   </rawData>
   <valid>
    <magTotalFieldCalc uom="nT">1.5</magTotalFieldCalc>
    <magDipAngleCalc uom="dega">1.5</magDipAngleCalc>
    <gravTotalFieldCalc uom="gn">1.5</gravTotalFieldCalc>
   </valid>
   <matrixCov>
    <varianceNN uom="ft2">1.5</varianceNN>
    <varianceNE uom="ft2">1.5</varianceNE>
    <varianceNVert uom="ft2">1.5</varianceNVert>
    <varianceEE uom="ft2">1.5</varianceEE>
    <varianceEVert uom="ft2">1.5</varianceEVert>
    <varianceVertVert uom="ft2">1.5</varianceVertVert>
   </matrixCov>
   <commonData>
    <comments>qc: G;B</comments>
   </commonData>
  </trajectoryStation>
  <trajectoryStation uid="stn-5">
   <typeTrajStation>magnetic multi-shot</typeTrajStation>
   <md uom="ft">199.99999699630135</md>
   <incl uom="dega">0.4300000020051476</incl>
   <azi uom="dega">245.21999241216903</azi>
   <magXAxialCorUsed>false</magXAxialCorUsed>
   <sagCorUsed>false</sagCorUsed>
   <magDrlstrCorUsed>false</magDrlstrCorUsed>
   <MSACorUsed>false</MSACorUsed>
   <gravTotalFieldReference uom="gn">1.0</gravTotalFieldReference>
   <magTotalFieldReference uom="nT">50000.0</magTotalFieldReference>
   <magDipAngleReference uom="dega">65.0</magDipAngleReference>
   <rawData>
    <gravTran1Raw uom="gn">0.01</gravTran1Raw>
   </rawData>
   <valid>
    <magTotalFieldCalc uom="nT">1.5</magTotalFieldCalc>
    <magDipAngleCalc uom="dega">1.5</magDipAngleCalc>
    <gravTotalFieldCalc uom="gn">1.5</gravTotalFieldCalc>
   </valid>
   <matrixCov>
    <varianceNN uom="ft2">1.5</varianceNN>
    <varianceNE uom="ft2">1.5</varianceNE>
    <varianceNVert uom="ft2">1.5</varianceNVert>
    <varianceEE uom="ft2">1.5</varianceEE>
    <varianceEVert uom="ft2">1.5</varianceEVert>
    <varianceVertVert uom="ft2">1.5</varianceVertVert>
   </matrixCov>
   <commonData>
    <comments>qc: G;B</comments>
   </commonData>
  </trajectoryStation>
  <commonData>
   <sourceName>boresight 0.1.0</sourceName>
   <comments>units=ft; station_type=magnetic multi-shot; ref_gravity_g=1; ref_b_total_nt=50000; ref_dip_deg=65</comments>
  </commonData>
 </trajectory>
</trajectorys>
