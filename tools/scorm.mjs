// Build the SCORM 1.2 package: dist/fullcar-scorm.zip holds imsmanifest.xml and the single file
// dist/fullcar.html (tools/dist.mjs writes it). The manifest's organisation has one item for the
// whole page and one for each ready exercise (www/lib/exercise.js), each launching the same file
// with its exercise in `parameters`; inside an LMS the page reports score and status through the
// SCORM 1.2 API (www/lib/scorm.js), outside one it works unchanged. The zip is written here, stored
// without compression (the file is mostly base64 text already), so no zip package is needed.
// Manifest layout per SCORM 1.2 CAM (ADL, 2001): IMS Content Packaging 1.1.2 with the adlcp namespace.
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { READY_EXERCISES, encodeExercise } from "../www/lib/exercise.js";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const single = path.join(root, "dist", "fullcar.html");
const out = path.join(root, "dist", "fullcar-scorm.zip");

/** CRC-32 (IEEE 802.3, as zip uses) of a buffer. */
export function crc32(bytes) {
  let crc = 0xffffffff;
  for (const byte of bytes) {
    crc ^= byte;
    for (let k = 0; k < 8; k += 1) crc = (crc >>> 1) ^ (0xedb88320 & -(crc & 1));
  }
  return (crc ^ 0xffffffff) >>> 0;
}

/** A zip archive of [{ name, data: Buffer }], stored (method 0), as PKWARE's APPNOTE lays it out. */
export function zipStored(files) {
  const locals = [];
  const centrals = [];
  let offset = 0;
  const dosTime = 0; // 00:00:00
  const dosDate = (1 << 5) | 1; // 1980-01-01: a reproducible archive
  for (const { name, data } of files) {
    const nameBytes = Buffer.from(name, "utf8");
    const crc = crc32(data);
    const local = Buffer.alloc(30);
    local.writeUInt32LE(0x04034b50, 0);
    local.writeUInt16LE(20, 4); // version needed
    local.writeUInt16LE(0x0800, 6); // UTF-8 names
    local.writeUInt16LE(0, 8); // stored
    local.writeUInt16LE(dosTime, 10);
    local.writeUInt16LE(dosDate, 12);
    local.writeUInt32LE(crc, 14);
    local.writeUInt32LE(data.length, 18);
    local.writeUInt32LE(data.length, 22);
    local.writeUInt16LE(nameBytes.length, 26);
    local.writeUInt16LE(0, 28);
    locals.push(local, nameBytes, data);
    const central = Buffer.alloc(46);
    central.writeUInt32LE(0x02014b50, 0);
    central.writeUInt16LE(20, 4); // made by
    central.writeUInt16LE(20, 6);
    central.writeUInt16LE(0x0800, 8);
    central.writeUInt16LE(0, 10);
    central.writeUInt16LE(dosTime, 12);
    central.writeUInt16LE(dosDate, 14);
    central.writeUInt32LE(crc, 16);
    central.writeUInt32LE(data.length, 20);
    central.writeUInt32LE(data.length, 24);
    central.writeUInt16LE(nameBytes.length, 28);
    central.writeUInt32LE(offset, 42);
    centrals.push(central, nameBytes);
    offset += 30 + nameBytes.length + data.length;
  }
  const centralSize = centrals.reduce((n, b) => n + b.length, 0);
  const end = Buffer.alloc(22);
  end.writeUInt32LE(0x06054b50, 0);
  end.writeUInt16LE(files.length, 8);
  end.writeUInt16LE(files.length, 10);
  end.writeUInt32LE(centralSize, 12);
  end.writeUInt32LE(offset, 16);
  return Buffer.concat([...locals, ...centrals, end]);
}

const xml = (text) => String(text).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");

/** The manifest: one organisation, the whole page and each ready exercise as a SCO of the one file. */
export function manifest(exercises = READY_EXERCISES) {
  const items = [
    { id: "ITEM-explore", title: "The full-car suspension model (explore)", parameters: "" },
    ...exercises.map((spec, i) => ({ id: `ITEM-exercise-${i + 1}`, title: `Exercise: ${spec.title}`, parameters: `?exercise=${encodeExercise(spec)}` })),
  ];
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="fullcar-scorm" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="ORG-fullcar">
    <organization identifier="ORG-fullcar">
      <title>Vibrations of a car suspension: the full-car model</title>
${items.map((item) => `      <item identifier="${item.id}" identifierref="RES-fullcar" isvisible="true"${item.parameters ? ` parameters="${xml(item.parameters)}"` : ""}>
        <title>${xml(item.title)}</title>
      </item>`).join("\n")}
    </organization>
  </organizations>
  <resources>
    <resource identifier="RES-fullcar" type="webcontent" adlcp:scormtype="sco" href="fullcar.html">
      <file href="fullcar.html"/>
    </resource>
  </resources>
</manifest>
`;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  if (!fs.existsSync(single)) {
    console.error("scorm: dist/fullcar.html is missing; run `make dist` (tools/dist.mjs) first");
    process.exit(1);
  }
  const zip = zipStored([
    { name: "imsmanifest.xml", data: Buffer.from(manifest(), "utf8") },
    { name: "fullcar.html", data: fs.readFileSync(single) },
  ]);
  fs.writeFileSync(out, zip);
  console.log(`scorm: dist/fullcar-scorm.zip ${(zip.length / 1024).toFixed(0)} KiB (SCORM 1.2: the page and ${READY_EXERCISES.length} exercises)`);
}
