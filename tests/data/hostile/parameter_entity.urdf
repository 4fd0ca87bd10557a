<?xml version="1.0"?>
<!DOCTYPE robot [<!ENTITY % remote SYSTEM "http://example.invalid/evil.dtd"> %remote;]>
<robot name="r"><link name="a"/></robot>
