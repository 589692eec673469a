// all_headers_98.cpp: includes every header of the emulator's SDK and uses the
// header-only code in them, compiled the way robot code is (-std=gnu++98
// -fpermissive), so that a header robot code cannot compile breaks the build.
//
// api.cmake warns at configure time about an SDK header missing from this
// list. Left out: OPENR/core_macro.h, which includes the object's generated
// "entry.h" (the sample-robot builds cover it).

#include <Types.h>
#include <apsys.h>
#include <DownloaderError.h>
#include <EventID.h>
#include <MailerError.h>
#include <MCOOP.h>
#include <MCOOPError.h>
#include <MCOOPTypes.h>
#include <ObjectEntryTable.h>
#include <OID.h>
#include <SystemError.h>
#include <SystemResource.h>
#include <SystemTime.h>
#include <TID.h>
#include <Time_a.h>
#include <TimeEventInfo.h>
#include <WellknownOID.h>
#include <R4000/README.h>

#include <OPENR/MWInformationTypes.h>
#include <OPENR/OCalendarTime.h>
#include <OPENR/ODataArchive.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/ODebug.h>
#include <OPENR/OFbkImage.h>
#include <OPENR/OList.h>
#include <OPENR/OMemoryLocator.h>
#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OObserverInfo.h>
#include <OPENR/OObserverVector.h>
#include <OPENR/OPENR.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OPENREvent.h>
#include <OPENR/OPENRMessages.h>
#include <OPENR/OPower.h>
#include <OPENR/OPrimitiveControl.h>
#include <OPENR/OStatus.h>
#include <OPENR/OSubject.h>
#include <OPENR/OSubjectInfo.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OTLStatus.h>
#include <OPENR/OTime.h>
#include <OPENR/OUnits.h>
#include <OPENR/ObjcommEvent.h>
#include <OPENR/ObjcommMessages.h>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/RCRegion.h>
#include <OPENR/stub_macro.h>
#include <ant.h>
#include <MCOOP/ant.h>
#include <MCOOP/antEnvMsg.h>
#include <antEnvMsg.h>
#include <antEnvBaseMsg.h>
#include <antEnvInternalMsg.h>
#include <antIOStream.h>
#include <antModuleRef.h>
#include <antSharedBuffer.h>
#include <antSharedBufferDef.h>
#include <antSharedBufferFunc.h>
#include <antTypes.h>
#include <DNSEndpointErr.h>
#include <DNSEndpointMsg.h>
#include <EndpointTypes.h>
#include <IPAddress.h>
#include <Internet.h>
#include <TCPEndpointMsg.h>
#include <UDPEndpointMsg.h>
#include <ERA201D1.h>
#include <EtherDriverMsg.h>
#include <EtherTypes.h>
#include <HWAddress.h>
#include <IPv4Types.h>
#include <WLANDriverMsg.h>
// Aperios' and the libraries' insides: the names exist, with Sony's includes.
#include <AnalyzerAPI.h>
#include <AnalyzerError.h>
#include <AnalyzerTypes.h>
#include <BaseRegister.h>
#include <CPURegisterInfo.h>
#include <ContextInfo.h>
#include <EventInfo.h>
#include <ExecSpaceInfo.h>
#include <MAVTypes.h>
#include <MetaSpaceConf.h>
#include <ObletDependencyDescr.h>
#include <ObletDependencyDescrList.h>
#include <ObletInitInfo.h>
#include <ObletManagerTypes.h>
#include <ObletSpec.h>
#include <Params.h>
#include <RegistryTypes.h>
#include <RelocationInfo.h>
#include <SegmentInfo.h>
#include <SnapShotHdr.h>
#include <ThreadInfo.h>
#include <escseqs.h>
#include <R4000/CPU.h>
#include <R4000/FPU.h>
#include <R4000/FixedPtr.h>
#include <R4000/MIPSRelocationEntry.h>
#include <R4000/MIPSRelocationEntryTable.h>
#include <R4000/MIPSRelocationInfo.h>
#include <R4000/MIPSRelocationType.h>
#include <OPENR/ArrayStack.h>
#include <OPENR/DataManager.h>
#include <OPENR/FastAllocator.h>
#include <OPENR/MemoryMapAgent.h>
#include <OPENR/ODeque.h>
#include <OPENR/OPENRServices.h>
#include <OPENR/OPair.h>
#include <OPENR/OQueue.h>
#include <OPENR/OShmPtr.h>
#include <OPENR/OShmPtrBase.h>
#include <OPENR/OVRData.h>
#include <OPENR/SharedMemoryAllocator.h>
#include <OPENR/SharedMemoryHeader.h>
#include <OPENR/ShmNormalAllocator.h>
#include <OPENR/ShmUnitAllocator.h>
#include <OPENR/StackAllocator.h>
// Util.h last: its min and max macros would break the standard headers after it.
#include <Util.h>

// Every member of the templates, as C++98 sees them.
template class OList<int, 4>;

// The inline members, in the way Sony's samples call them.
int AllHeaders98Use(OCommandVectorData* cmd, OFbkImageVectorData* fbk, OCdtVectorData* cdt) {
    cmd->SetNumData(1);
    cmd->GetInfo(0)->Set(odataJOINT_COMMAND2, oprimitiveID_UNDEF, ocommandMAX_FRAMES);
    OJointCommandValue2* jval = (OJointCommandValue2*)cmd->GetData(0)->value;
    jval[0].value = oradians(10.0);

    OFbkImage layer_c(fbk->GetInfo(ofbkimageLAYER_C), fbk->GetData(ofbkimageLAYER_C),
                      ofbkimageBAND_CDT);
    int hits = 0;
    if (layer_c.IsValid() && layer_c.ColorFrequency(ocdtCHANNEL0) >= 10) {
        for (int y = 0; y < layer_c.Height() - 1; y++) {
            for (int x = 0; x < layer_c.Width(); x++) {
                if (layer_c.Pixel(x, y) & ocdtCHANNEL0) hits++;
            }
        }
    }

    cdt->SetNumData(1);
    cdt->GetInfo(0)->Init(oprimitiveID_UNDEF, ocdtCHANNEL0);
    cdt->GetInfo(0)->Set(0, 200, 150, 140, 100);

    OPowerStatus status;
    status.Set(orsbALL, obsbALL, opsoREMAINING_CAPACITY_NOT_NOTIFY, opsoTEMPERATURE_NOT_NOTIFY,
               opsoTIME_DIF_NOT_NOTIFY, opsoVOLUME_NOT_NOTIFY);
    OBootCondition boot(obcbPAUSE_SW);
    OPrimitiveControl_CameraParam wb(ocamparamWB_OUTDOOR_MODE);
    OPrimitiveControl_SpeakerVolume volume(ospkvol10dB);
    OList<int, 4> list;
    list.PushBack(hits);
    OList<int, 4>::Iterator last = list.End();
    for (OList<int, 4>::Iterator it = list.Begin(); it != last; ++it) hits += *it;
    EtherDriverGetMACAddressMsg mac;
    mac.address = EtherMACAddress(0x02, 0, 10, 0, 1, 100);
    if (mac.address.IsMulticast() || mac.address.IsBroadcast()) hits++;
    std::cout << mac.address << etherStatusStr(ETHER_OK);
    HWAddress hw;
    hw.Init();

    return hits + (int)boot.bitmap + (int)wb.camparam + (int)volume.volume +
           (int)(status.robotStatus & orsbPAUSE);
}
