<?xml version="1.0"?>
<!DOCTYPE robot [<!ENTITY ext SYSTEM "file:///etc/hostname">]>
<robot name="x">&ext;<link name="base"/></robot>
