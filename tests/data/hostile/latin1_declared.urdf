<?xml version="1.0" encoding="ISO-8859-1"?>
<robot name="hostilé">
  <link name="base"/>
</robot>
