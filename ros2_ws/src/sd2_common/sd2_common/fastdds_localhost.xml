<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS participant profile that the sd2 launcher (run_stack.py) gives its node processes and itself
  when ROS_AUTOMATIC_DISCOVERY_RANGE is LOCALHOST and the user has set no profile of their own
  (FASTRTPS_DEFAULT_PROFILES_FILE / FASTDDS_DEFAULT_PROFILES_FILE, ./DEFAULT_FASTRTPS_PROFILES.xml).

  Only the discovery timing differs from Fast DDS's defaults; transports, locators and initial peers stay
  what rmw_fastrtps sets up for LOCALHOST (unicast to 127.0.0.1 only, no multicast: checked with strace).

  Why: at start-up some pairs of the graph's participants missed each other's initial announcements and
  met only at the next periodic one (every 3 s by default), which held the first tick back by up to 3 s.
  With an announcement every 0.5 s the start-up took 3.5-5.3 s instead of 4.3-7.0 s under a load average
  of 9 (docs/benchmarks.md, "Start-up"). The lease (how long a silent participant is kept) stays 20 s.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="sd2_localhost_discovery" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>20</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
