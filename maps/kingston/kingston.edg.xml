<?xml version="1.0" encoding="UTF-8"?>
<!-- Kingston, Ontario-like network, SUMO plain XML, WGS84 lon/lat (x=lon y=lat z=m).
     Laid out by tools/layout_plain.py; see README.md. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="on1" from="on_ea" to="on_jo" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-on1" from="on_jo" to="on_ea" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="on2" from="on_jo" to="on_br" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-on2" from="on_br" to="on_jo" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="on3" from="on_br" to="on_pr" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-on3" from="on_pr" to="on_br" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="on4" from="on_pr" to="on_qu" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-on4" from="on_qu" to="on_pr" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="on5" from="on_qu" to="on_bk" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-on5" from="on_bk" to="on_qu" name="Ontario Street" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ki1" from="ki_ws" to="ki_ea" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ki1" from="ki_ea" to="ki_ws" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ki2" from="ki_ea" to="ki_jo" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ki2" from="ki_jo" to="ki_ea" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ki3" from="ki_jo" to="ki_br" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ki3" from="ki_br" to="ki_jo" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ki4" from="ki_br" to="ki_pr" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ki4" from="ki_pr" to="ki_br" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ki5" from="ki_pr" to="ki_qu" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ki5" from="ki_qu" to="ki_pr" name="King Street East" priority="8" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="we1" from="we_ws" to="we_ea" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-we1" from="we_ea" to="we_ws" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="we2" from="we_ea" to="we_jo" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-we2" from="we_jo" to="we_ea" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="we3" from="we_jo" to="we_br" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-we3" from="we_br" to="we_jo" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="we4" from="we_br" to="we_pr" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-we4" from="we_pr" to="we_br" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="we5" from="we_pr" to="we_qu" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-we5" from="we_qu" to="we_pr" name="Wellington Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ba1" from="ba_ws" to="ba_ea" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ba1" from="ba_ea" to="ba_ws" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ba2" from="ba_ea" to="ba_jo" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ba2" from="ba_jo" to="ba_ea" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ba3" from="ba_jo" to="ba_br" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ba3" from="ba_br" to="ba_jo" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ba4" from="ba_br" to="ba_pr" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ba4" from="ba_pr" to="ba_br" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ba5" from="ba_pr" to="ba_qu" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ba5" from="ba_qu" to="ba_pr" name="Bagot Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="sy1" from="sy_ws" to="sy_ea" name="Sydenham Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-sy1" from="sy_ea" to="sy_ws" name="Sydenham Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="sy2" from="sy_ea" to="sy_jo" name="Sydenham Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-sy2" from="sy_jo" to="sy_ea" name="Sydenham Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="sy3" from="sy_jo" to="sy_br" name="Sydenham Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-sy3" from="sy_br" to="sy_jo" name="Sydenham Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="sy4" from="sy_br" to="mo_pr" name="Sydenham Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-sy4" from="mo_pr" to="sy_br" name="Sydenham Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="cl1" from="cl_ws" to="cl_ea" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-cl1" from="cl_ea" to="cl_ws" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="cl2" from="cl_ea" to="cl_jo" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-cl2" from="cl_jo" to="cl_ea" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="cl3" from="cl_jo" to="cl_br" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-cl3" from="cl_br" to="cl_jo" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="cl4" from="cl_br" to="cl_pr" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-cl4" from="cl_pr" to="cl_br" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="cl5" from="cl_pr" to="cl_qu" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-cl5" from="cl_qu" to="cl_pr" name="Clergy Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="qu1" from="on_qu" to="ki_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-qu1" from="ki_qu" to="on_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="qu2" from="ki_qu" to="we_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-qu2" from="we_qu" to="ki_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="qu3" from="we_qu" to="ba_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-qu3" from="ba_qu" to="we_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="qu4" from="ba_qu" to="mo_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-qu4" from="mo_qu" to="ba_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="qu5" from="mo_qu" to="cl_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-qu5" from="cl_qu" to="mo_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="qu6" from="cl_qu" to="di_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-qu6" from="di_qu" to="cl_qu" name="Queen Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="br1" from="on_br" to="ki_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-br1" from="ki_br" to="on_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="br2" from="ki_br" to="we_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-br2" from="we_br" to="ki_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="br3" from="we_br" to="ba_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-br3" from="ba_br" to="we_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="br4" from="ba_br" to="sy_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-br4" from="sy_br" to="ba_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="br5" from="sy_br" to="cl_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-br5" from="cl_br" to="sy_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="br6" from="cl_br" to="di_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-br6" from="di_br" to="cl_br" name="Brock Street" priority="6" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ea1" from="on_ea" to="ki_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ea1" from="ki_ea" to="on_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ea2" from="ki_ea" to="we_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ea2" from="we_ea" to="ki_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ea3" from="we_ea" to="ba_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ea3" from="ba_ea" to="we_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ea4" from="ba_ea" to="sy_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ea4" from="sy_ea" to="ba_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ea5" from="sy_ea" to="cl_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ea5" from="cl_ea" to="sy_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ea6" from="cl_ea" to="di_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ea6" from="di_ea" to="cl_ea" name="Earl Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ws1" from="ki_ws" to="we_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ws1" from="we_ws" to="ki_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ws2" from="we_ws" to="ba_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ws2" from="ba_ws" to="we_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ws3" from="ba_ws" to="sy_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ws3" from="sy_ws" to="ba_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ws4" from="sy_ws" to="cl_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ws4" from="cl_ws" to="sy_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="ws5" from="cl_ws" to="di_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-ws5" from="di_ws" to="cl_ws" name="West Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="hw1" from="w401" to="gar_hww" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw1" from="gar_hww" to="w401" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw2" from="gar_hww" to="gar_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw2" from="gar_hw" to="gar_hww" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw3" from="gar_hw" to="gar_bw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw3" from="gar_bw" to="gar_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw4" from="gar_bw" to="gar_be" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="90"/>
        <param key="structure.under" value="Gardiners Road"/>
    </edge>
    <edge id="-hw4" from="gar_be" to="gar_bw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="90"/>
        <param key="structure.under" value="Gardiners Road"/>
    </edge>
    <edge id="hw5" from="gar_be" to="gar_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw5" from="gar_he" to="gar_be" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw6" from="gar_he" to="gar_hee" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw6" from="gar_hee" to="gar_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw7" from="gar_hee" to="sja_hww" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw7" from="sja_hww" to="gar_hee" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw8" from="sja_hww" to="sja_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw8" from="sja_hw" to="sja_hww" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw9" from="sja_hw" to="sja_bw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw9" from="sja_bw" to="sja_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw10" from="sja_bw" to="sja_be" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="90"/>
        <param key="structure.under" value="Sir John A. Macdonald Boulevard"/>
    </edge>
    <edge id="-hw10" from="sja_be" to="sja_bw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="90"/>
        <param key="structure.under" value="Sir John A. Macdonald Boulevard"/>
    </edge>
    <edge id="hw11" from="sja_be" to="sja_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw11" from="sja_he" to="sja_be" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw12" from="sja_he" to="sja_hee" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw12" from="sja_hee" to="sja_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw13" from="sja_hee" to="div_hww" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw13" from="div_hww" to="sja_hee" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw14" from="div_hww" to="div_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw14" from="div_hw" to="div_hww" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw15" from="div_hw" to="div_bw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw15" from="div_bw" to="div_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw16" from="div_bw" to="div_be" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="90"/>
        <param key="structure.under" value="Division Street"/>
    </edge>
    <edge id="-hw16" from="div_be" to="div_bw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="90"/>
        <param key="structure.under" value="Division Street"/>
    </edge>
    <edge id="hw17" from="div_be" to="div_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw17" from="div_he" to="div_be" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw18" from="div_he" to="div_hee" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw18" from="div_hee" to="div_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw19" from="div_hee" to="mon_hww" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw19" from="mon_hww" to="div_hee" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw20" from="mon_hww" to="mon_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw20" from="mon_hw" to="mon_hww" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw21" from="mon_hw" to="mon_bw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw21" from="mon_bw" to="mon_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw22" from="mon_bw" to="mon_be" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="90"/>
        <param key="structure.under" value="Montreal Street"/>
    </edge>
    <edge id="-hw22" from="mon_be" to="mon_bw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="90"/>
        <param key="structure.under" value="Montreal Street"/>
    </edge>
    <edge id="hw23" from="mon_be" to="mon_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw23" from="mon_he" to="mon_be" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw24" from="mon_he" to="mon_hee" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw24" from="mon_hee" to="mon_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw25" from="mon_hee" to="crb_w" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw25" from="crb_w" to="mon_hee" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw26" from="crb_w" to="crb_e" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="195"/>
        <param key="structure.under" value="Cataraqui River"/>
    </edge>
    <edge id="-hw26" from="crb_e" to="crb_w" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="195"/>
        <param key="structure.under" value="Cataraqui River"/>
    </edge>
    <edge id="hw27" from="crb_e" to="h15_hww" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw27" from="h15_hww" to="crb_e" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw28" from="h15_hww" to="h15_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw28" from="h15_hw" to="h15_hww" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw29" from="h15_hw" to="h15_uw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw29" from="h15_uw" to="h15_hw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw30" from="h15_uw" to="h15_ue" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 15 bridge"/>
    </edge>
    <edge id="-hw30" from="h15_ue" to="h15_uw" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 15 bridge"/>
    </edge>
    <edge id="hw31" from="h15_ue" to="h15_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw31" from="h15_he" to="h15_ue" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw32" from="h15_he" to="h15_hee" name="Highway 401" priority="13" numLanes="3" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw32" from="h15_hee" to="h15_he" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hw33" from="h15_hee" to="e401" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hw33" from="e401" to="h15_hee" name="Highway 401" priority="13" numLanes="2" speed="27.78" width="3.75">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="gar_ebo" from="gar_hw" to="gar_rs" name="Highway 401 ramp (Gardiners Road)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5747300,44.2646405 -76.5729584,44.2645761 -76.5712442,44.2640457 -76.5698909,44.2634721">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="gar_ebi" from="gar_rs" to="gar_he" name="Highway 401 ramp (Gardiners Road)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5698909,44.2634721 -76.5685058,44.2642538 -76.5669837,44.2650301 -76.5652700,44.2653595">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="gar_wbo" from="gar_he" to="gar_rn" name="Highway 401 ramp (Gardiners Road)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5652700,44.2653595 -76.5670416,44.2654239 -76.5687558,44.2659543 -76.5701091,44.2665279">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="gar_wbi" from="gar_rn" to="gar_hw" name="Highway 401 ramp (Gardiners Road)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5701091,44.2665279 -76.5714942,44.2657462 -76.5730163,44.2649699 -76.5747300,44.2646405">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="sja_ebo" from="sja_hw" to="sja_rs" name="Highway 401 ramp (Sir John A. Macdonald Boulevard)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5487300,44.2666165 -76.5469584,44.2665521 -76.5452442,44.2660217 -76.5438481,44.2654500">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="sja_ebi" from="sja_rs" to="sja_he" name="Highway 401 ramp (Sir John A. Macdonald Boulevard)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5438481,44.2654500 -76.5425058,44.2662298 -76.5409837,44.2670061 -76.5392700,44.2673355">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="sja_wbo" from="sja_he" to="sja_rn" name="Highway 401 ramp (Sir John A. Macdonald Boulevard)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5392700,44.2673355 -76.5410416,44.2673999 -76.5427558,44.2679303 -76.5441519,44.2685020">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="sja_wbi" from="sja_rn" to="sja_hw" name="Highway 401 ramp (Sir John A. Macdonald Boulevard)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5441519,44.2685020 -76.5454942,44.2677222 -76.5470163,44.2669459 -76.5487300,44.2666165">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="div_ebo" from="div_hw" to="div_rs" name="Highway 401 ramp (Division Street)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5092300,44.2696185 -76.5074584,44.2695541 -76.5057442,44.2690237 -76.5039968,44.2684915">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="div_ebi" from="div_rs" to="div_he" name="Highway 401 ramp (Division Street)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5039968,44.2684915 -76.5030058,44.2692318 -76.5014837,44.2700081 -76.4997700,44.2703375">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="div_wbo" from="div_he" to="div_rn" name="Highway 401 ramp (Division Street)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4997700,44.2703375 -76.5015416,44.2704019 -76.5032558,44.2709323 -76.5050032,44.2714645">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="div_wbi" from="div_rn" to="div_hw" name="Highway 401 ramp (Division Street)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.5050032,44.2714645 -76.5059942,44.2707242 -76.5075163,44.2699479 -76.5092300,44.2696185">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="mon_ebo" from="mon_hw" to="mon_rs" name="Highway 401 ramp (Montreal Street)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4902300,44.2710625 -76.4884584,44.2709981 -76.4867442,44.2704677 -76.4854452,44.2698926">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="mon_ebi" from="mon_rs" to="mon_he" name="Highway 401 ramp (Montreal Street)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4854452,44.2698926 -76.4840058,44.2706758 -76.4824837,44.2714521 -76.4807700,44.2717815">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="mon_wbo" from="mon_he" to="mon_rn" name="Highway 401 ramp (Montreal Street)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4807700,44.2717815 -76.4825416,44.2718459 -76.4842558,44.2723763 -76.4855548,44.2729514">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="mon_wbi" from="mon_rn" to="mon_hw" name="Highway 401 ramp (Montreal Street)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4855548,44.2729514 -76.4869942,44.2721682 -76.4885163,44.2713919 -76.4902300,44.2710625">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="h15_ebo" from="h15_hw" to="h15_rs" name="Highway 401 ramp (Highway 15)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4497300,44.2741405 -76.4479584,44.2740761 -76.4462442,44.2735457 -76.4452339,44.2729794">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="h15_ebi" from="h15_rs" to="h15_he" name="Highway 401 ramp (Highway 15)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4452339,44.2729794 -76.4435058,44.2737538 -76.4419837,44.2745301 -76.4402700,44.2748595">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="h15_wbo" from="h15_he" to="h15_rn" name="Highway 401 ramp (Highway 15)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4402700,44.2748595 -76.4420416,44.2749239 -76.4437558,44.2754543 -76.4447661,44.2760206">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="h15_wbi" from="h15_rn" to="h15_hw" name="Highway 401 ramp (Highway 15)" priority="7" numLanes="1" speed="13.89" width="4.00" shape="-76.4447661,44.2760206 -76.4464942,44.2752462 -76.4480163,44.2744699 -76.4497300,44.2741405">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="pr1" from="on_pr" to="ki_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-pr1" from="ki_pr" to="on_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="pr2" from="ki_pr" to="we_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-pr2" from="we_pr" to="ki_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="pr3" from="we_pr" to="ba_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-pr3" from="ba_pr" to="we_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="pr4" from="ba_pr" to="mo_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-pr4" from="mo_pr" to="ba_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="pr5" from="mo_pr" to="cl_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-pr5" from="cl_pr" to="mo_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="pr6" from="cl_pr" to="di_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-pr6" from="di_pr" to="cl_pr" name="Princess Street" priority="9" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="pr7" from="di_pr" to="al_pr" name="Princess Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-pr7" from="al_pr" to="di_pr" name="Princess Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="pr8" from="al_pr" to="co_pr" name="Princess Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-pr8" from="co_pr" to="al_pr" name="Princess Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="pr9" from="co_pr" to="po_pr" name="Princess Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-pr9" from="po_pr" to="co_pr" name="Princess Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="pr10" from="po_pr" to="sj_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-pr10" from="sj_pr" to="po_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="pr11" from="sj_pr" to="jc_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-pr11" from="jc_pr" to="sj_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="pr12" from="jc_pr" to="ce_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-pr12" from="ce_pr" to="jc_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="pr13" from="ce_pr" to="ga_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-pr13" from="ga_pr" to="ce_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="pr14" from="ga_pr" to="pr_w" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-pr14" from="pr_w" to="ga_pr" name="Princess Street" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="jo1" from="on_jo" to="ki_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-jo1" from="ki_jo" to="on_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="jo2" from="ki_jo" to="we_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-jo2" from="we_jo" to="ki_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="jo3" from="we_jo" to="ba_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-jo3" from="ba_jo" to="we_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="jo4" from="ba_jo" to="sy_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-jo4" from="sy_jo" to="ba_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="jo5" from="sy_jo" to="cl_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-jo5" from="cl_jo" to="sy_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="jo6" from="cl_jo" to="di_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-jo6" from="di_jo" to="cl_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="jo7" from="di_jo" to="al_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-jo7" from="al_jo" to="di_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="jo8" from="al_jo" to="po_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-jo8" from="po_jo" to="al_jo" name="Johnson Street" priority="7" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="bt1" from="po_jo" to="sj_ba" name="Bath Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-bt1" from="sj_ba" to="po_jo" name="Bath Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="bt2" from="sj_ba" to="ce_ba" name="Bath Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-bt2" from="ce_ba" to="sj_ba" name="Bath Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="bt3" from="ce_ba" to="ga_ba" name="Bath Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-bt3" from="ga_ba" to="ce_ba" name="Bath Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="bt4" from="ga_ba" to="bt_w" name="Bath Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-bt4" from="bt_w" to="ga_ba" name="Bath Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="kw1" from="ki_ws" to="al_kw" name="King Street West" priority="8" numLanes="1" speed="13.89" width="3.30" shape="-76.4844441,44.2275950 -76.4854457,44.2270919 -76.4866282,44.2266208 -76.4879916,44.2261815 -76.4895359,44.2257742 -76.4912610,44.2253987 -76.4931671,44.2250552 -76.4952540,44.2247435 -76.4975218,44.2244638 -76.4999704,44.2242159 -76.5026000,44.2240000">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-kw1" from="al_kw" to="ki_ws" name="King Street West" priority="8" numLanes="1" speed="13.89" width="3.30" shape="-76.5026000,44.2240000 -76.4999704,44.2242159 -76.4975218,44.2244638 -76.4952540,44.2247435 -76.4931671,44.2250552 -76.4912610,44.2253987 -76.4895359,44.2257742 -76.4879916,44.2261815 -76.4866282,44.2266208 -76.4854457,44.2270919 -76.4844441,44.2275950">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="kw2" from="al_kw" to="po_kw" name="King Street West" priority="8" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-kw2" from="po_kw" to="al_kw" name="King Street West" priority="8" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="kw3" from="po_kw" to="sj_kw" name="King Street West" priority="8" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-kw3" from="sj_kw" to="po_kw" name="King Street West" priority="8" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="fr1" from="sj_kw" to="ga_fr" name="Front Road" priority="7" numLanes="1" speed="16.67" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-fr1" from="ga_fr" to="sj_kw" name="Front Road" priority="7" numLanes="1" speed="16.67" width="3.30">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="fr2" from="ga_fr" to="fr_w" name="Front Road" priority="7" numLanes="1" speed="16.67" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-fr2" from="fr_w" to="ga_fr" name="Front Road" priority="7" numLanes="1" speed="16.67" width="3.30">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="al1" from="al_kw" to="al_jo" name="Alfred Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-al1" from="al_jo" to="al_kw" name="Alfred Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="al2" from="al_jo" to="al_pr" name="Alfred Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-al2" from="al_pr" to="al_jo" name="Alfred Street" priority="5" numLanes="1" speed="11.11" width="3.20">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="po1" from="po_kw" to="po_jo" name="Portsmouth Avenue" priority="7" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-po1" from="po_jo" to="po_kw" name="Portsmouth Avenue" priority="7" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="po2" from="po_jo" to="po_pr" name="Portsmouth Avenue" priority="7" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-po2" from="po_pr" to="po_jo" name="Portsmouth Avenue" priority="7" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="ce1" from="ce_ba" to="ce_pr" name="Centennial Drive" priority="6" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-ce1" from="ce_pr" to="ce_ba" name="Centennial Drive" priority="6" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="co1" from="dn_co" to="co_pr" name="Concession Street" priority="7" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-co1" from="co_pr" to="dn_co" name="Concession Street" priority="7" numLanes="1" speed="13.89" width="3.30">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="sj1" from="sj_kw" to="sj_ba" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-sj1" from="sj_ba" to="sj_kw" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="sj2" from="sj_ba" to="sj_pr" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-sj2" from="sj_pr" to="sj_ba" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="sj3" from="sj_pr" to="sj_jc" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-sj3" from="sj_jc" to="sj_pr" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="sj4" from="sj_jc" to="sja_rs" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50" shape="-76.5290000,44.2530000 -76.5317247,44.2543960 -76.5341738,44.2557585 -76.5363474,44.2570874 -76.5382455,44.2583827 -76.5398681,44.2596445 -76.5412151,44.2608727 -76.5422867,44.2620674 -76.5430827,44.2632285 -76.5436032,44.2643560 -76.5438481,44.2654500">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-sj4" from="sja_rs" to="sj_jc" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50" shape="-76.5438481,44.2654500 -76.5436032,44.2643560 -76.5430827,44.2632285 -76.5422867,44.2620674 -76.5412151,44.2608727 -76.5398681,44.2596445 -76.5382455,44.2583827 -76.5363474,44.2570874 -76.5341738,44.2557585 -76.5317247,44.2543960 -76.5290000,44.2530000">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="sj5" from="sja_rs" to="sja_us" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-sj5" from="sja_us" to="sja_rs" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="sj6" from="sja_us" to="sja_un" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 401"/>
    </edge>
    <edge id="-sj6" from="sja_un" to="sja_us" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 401"/>
    </edge>
    <edge id="sj7" from="sja_un" to="sja_rn" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-sj7" from="sja_rn" to="sja_un" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="sj8" from="sja_rn" to="sja_n" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-sj8" from="sja_n" to="sja_rn" name="Sir John A. Macdonald Boulevard" priority="10" numLanes="2" speed="19.44" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="jc1" from="jc_pr" to="sj_jc" name="John Counter Boulevard" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-jc1" from="sj_jc" to="jc_pr" name="John Counter Boulevard" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="jc2" from="sj_jc" to="di_jc" name="John Counter Boulevard" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-jc2" from="di_jc" to="sj_jc" name="John Counter Boulevard" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="jc3" from="di_jc" to="mo_jc" name="John Counter Boulevard" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-jc3" from="mo_jc" to="di_jc" name="John Counter Boulevard" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="ga1" from="ga_fr" to="ga_ba" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-ga1" from="ga_ba" to="ga_fr" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="ga2" from="ga_ba" to="ga_pr" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="-ga2" from="ga_pr" to="ga_ba" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="commercial"/>
    </edge>
    <edge id="ga3" from="ga_pr" to="gar_rs" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-ga3" from="gar_rs" to="ga_pr" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="ga4" from="gar_rs" to="gar_us" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-ga4" from="gar_us" to="gar_rs" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="ga5" from="gar_us" to="gar_un" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 401"/>
    </edge>
    <edge id="-ga5" from="gar_un" to="gar_us" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 401"/>
    </edge>
    <edge id="ga6" from="gar_un" to="gar_rn" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-ga6" from="gar_rn" to="gar_un" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="ga7" from="gar_rn" to="gar_n" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-ga7" from="gar_n" to="gar_rn" name="Gardiners Road" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="di1" from="di_ws" to="di_ea" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-di1" from="di_ea" to="di_ws" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="di2" from="di_ea" to="di_jo" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-di2" from="di_jo" to="di_ea" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="di3" from="di_jo" to="di_br" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-di3" from="di_br" to="di_jo" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="di4" from="di_br" to="di_pr" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-di4" from="di_pr" to="di_br" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="di5" from="di_pr" to="di_qu" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-di5" from="di_qu" to="di_pr" name="Division Street" priority="9" numLanes="2" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="di6" from="di_qu" to="dn_co" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-di6" from="dn_co" to="di_qu" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="di7" from="dn_co" to="di_jc" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-di7" from="di_jc" to="dn_co" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="di8" from="di_jc" to="div_rs" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-di8" from="div_rs" to="di_jc" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="di9" from="div_rs" to="div_us" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-di9" from="div_us" to="div_rs" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="di10" from="div_us" to="div_un" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 401"/>
    </edge>
    <edge id="-di10" from="div_un" to="div_us" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 401"/>
    </edge>
    <edge id="di11" from="div_un" to="div_rn" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-di11" from="div_rn" to="div_un" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="di12" from="div_rn" to="div_n" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-di12" from="div_n" to="div_rn" name="Division Street" priority="10" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="mo1" from="mo_pr" to="mo_qu" name="Montreal Street" priority="8" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="-mo1" from="mo_qu" to="mo_pr" name="Montreal Street" priority="8" numLanes="1" speed="13.89" width="3.20">
        <param key="frontage" value="downtown"/>
    </edge>
    <edge id="mo2" from="mo_qu" to="mo_jc" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-mo2" from="mo_jc" to="mo_qu" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="mo3" from="mo_jc" to="mon_rs" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-mo3" from="mon_rs" to="mo_jc" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="mo4" from="mon_rs" to="mon_us" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-mo4" from="mon_us" to="mon_rs" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="mo5" from="mon_us" to="mon_un" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 401"/>
    </edge>
    <edge id="-mo5" from="mon_un" to="mon_us" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="underpass"/>
        <param key="structure.length" value="40"/>
        <param key="structure.over" value="Highway 401"/>
    </edge>
    <edge id="mo6" from="mon_un" to="mon_rn" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-mo6" from="mon_rn" to="mon_un" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="mo7" from="mon_rn" to="mon_n" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-mo7" from="mon_n" to="mon_rn" name="Montreal Street" priority="9" numLanes="2" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="h21" from="on_bk" to="cw_a" name="LaSalle Causeway" priority="9" numLanes="1" speed="13.89" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="causeway"/>
        <param key="structure.length" value="131"/>
    </edge>
    <edge id="-h21" from="cw_a" to="on_bk" name="LaSalle Causeway" priority="9" numLanes="1" speed="13.89" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="causeway"/>
        <param key="structure.length" value="131"/>
    </edge>
    <edge id="h22" from="cw_a" to="cw_b" name="LaSalle Causeway" priority="9" numLanes="1" speed="13.89" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="48"/>
        <param key="structure.under" value="Cataraqui River (bascule span)"/>
    </edge>
    <edge id="-h22" from="cw_b" to="cw_a" name="LaSalle Causeway" priority="9" numLanes="1" speed="13.89" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="48"/>
        <param key="structure.under" value="Cataraqui River (bascule span)"/>
    </edge>
    <edge id="h23" from="cw_b" to="cw_e" name="LaSalle Causeway" priority="9" numLanes="1" speed="13.89" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="causeway"/>
        <param key="structure.length" value="338"/>
    </edge>
    <edge id="-h23" from="cw_e" to="cw_b" name="LaSalle Causeway" priority="9" numLanes="1" speed="13.89" width="3.50">
        <param key="frontage" value="none"/>
        <param key="structure" value="causeway"/>
        <param key="structure.length" value="338"/>
    </edge>
    <edge id="h24" from="cw_e" to="rmc_g" name="Highway 2" priority="9" numLanes="1" speed="16.67" width="3.50">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="-h24" from="rmc_g" to="cw_e" name="Highway 2" priority="9" numLanes="1" speed="16.67" width="3.50">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="h25" from="rmc_g" to="h15_j" name="Highway 2" priority="9" numLanes="1" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-h25" from="h15_j" to="rmc_g" name="Highway 2" priority="9" numLanes="1" speed="16.67" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="h26" from="h15_j" to="h2_e" name="Highway 2" priority="9" numLanes="1" speed="22.22" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="-h26" from="h2_e" to="h15_j" name="Highway 2" priority="9" numLanes="1" speed="22.22" width="3.50">
        <param key="frontage" value="residential"/>
    </edge>
    <edge id="rg1" from="rmc_g" to="rmc1" name="Royal Military College Gate Road" priority="4" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="-rg1" from="rmc1" to="rmc_g" name="Royal Military College Gate Road" priority="4" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="rm1" from="rmc1" to="rmc2" name="Point Frederick Drive" priority="3" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="-rm1" from="rmc2" to="rmc1" name="Point Frederick Drive" priority="3" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="rm2" from="rmc2" to="rmc3" name="Point Frederick Drive" priority="3" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="-rm2" from="rmc3" to="rmc2" name="Point Frederick Drive" priority="3" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="rm3" from="rmc3" to="rmc4" name="Point Frederick Drive" priority="3" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="-rm3" from="rmc4" to="rmc3" name="Point Frederick Drive" priority="3" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="rm4" from="rmc4" to="rmc1" name="Point Frederick Drive" priority="3" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="-rm4" from="rmc1" to="rmc4" name="Point Frederick Drive" priority="3" numLanes="1" speed="8.33" width="3.20">
        <param key="frontage" value="campus"/>
    </edge>
    <edge id="hs1" from="h15_j" to="h15a" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hs1" from="h15a" to="h15_j" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hs2" from="h15a" to="h15b" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hs2" from="h15b" to="h15a" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hs3" from="h15b" to="h15_rs" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hs3" from="h15_rs" to="h15b" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hs4" from="h15_rs" to="h15_bs" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hs4" from="h15_bs" to="h15_rs" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hs5" from="h15_bs" to="h15_bn" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="80"/>
        <param key="structure.under" value="Highway 401"/>
    </edge>
    <edge id="-hs5" from="h15_bn" to="h15_bs" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
        <param key="structure" value="bridge"/>
        <param key="structure.length" value="80"/>
        <param key="structure.under" value="Highway 401"/>
    </edge>
    <edge id="hs6" from="h15_bn" to="h15_rn" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hs6" from="h15_rn" to="h15_bn" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="hs7" from="h15_rn" to="h15_n" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
    <edge id="-hs7" from="h15_n" to="h15_rn" name="Highway 15" priority="9" numLanes="1" speed="22.22" width="3.60">
        <param key="frontage" value="none"/>
    </edge>
</edges>
