// OPENRServices.h: the service names of OVirtualRobotComm and
// OVirtualRobotAudioComm, as constants for CONNECT.CFG-style wiring in code.
#ifndef _OPENRServices_h_DEFINED
#define _OPENRServices_h_DEFINED

const char* const ovrcommSENSOR = "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S";
const char* const ovrcommEFFECTOR = "OVirtualRobotComm.Effector.OCommandVectorData.O";
const char* const ovrcommMIC = "OVirtualRobotAudioComm.Mic.OSoundVectorData.S";
const char* const ovrcommSPEAKER = "OVirtualRobotAudioComm.Speaker.OSoundVectorData.O";
const char* const ovrcommFBK = "OVirtualRobotComm.FbkImageSensor.OFbkImageVectorData.S";
const char* const ovrcommALERT = "OVirtualRobotComm.Alert.OPrimitiveMapData.S";

#endif  // _OPENRServices_h_DEFINED
