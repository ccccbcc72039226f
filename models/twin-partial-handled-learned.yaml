# Learned by `clothsep learn` (behaviors/lab/learner.py): the base statistics
# file's counts plus the grasp outcomes and observations that episode and
# calibration logs attest (ground truth), a Dirichlet posterior per table row
# (counts + the base's counts, smoothed with alpha below).  Grasp tables per
# action (so per direction), observation tables per area.  The logs (by
# sha256) and the counts added are in the provenance; samples whose truth
# could not be attributed were set apart, not counted.
format: clothsep-statistics/1
name: twin-laundry-seed14-partial-handled
provenance: |-
  Measured in the twin (clothsep 0.1.0): 657 trials used, 4 discarded, 30 per cell, seed 14, world laundry, frames counted by the project's perception, the observation table from partial-occlusion piles only, the grasp tables from handled piles only; actions and settings from paper.yaml.
  Learned by clothsep learn (clothsep 0.1.0) on twin-partial-handled.yaml (sha256 3117a7bcfd1e76baa1931ef8bc01b13e43fbaf767e55a1436fe1fcc058b6ae0a) from 200 logs (200 episode, 0 calibration): 3219 grasp samples and 6832 observation samples added, 202 grasp and 10 observation samples set apart.
  - log sha256 cb1e2f9d31c09e623455acc3abb290600e93d0ec97de8dd673a716c6fb61f8be laundry-3-partial-handled-seed4001.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 65b78b2f726f771c9db63ed0c219bc3a2b02c1ae6b1e057b68eeb98510336353 laundry-3-partial-handled-seed4002.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 64b235a30bf1f7b543005748b9dd1bb8474b7d7175d015955ad292eb83edc250 laundry-3-partial-handled-seed4003.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 77e8f2d3153536e33f7588169ac19167b03d4e7a5b18b6a971d8eb9180604e2a laundry-3-partial-handled-seed4004.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 e08c9d79ee7e86921c0a6f92ef91c3a44eecd4679508c13713ecd02588df76bf laundry-3-partial-handled-seed4005.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 0637e06f0dbfb91a0fb869eb6f2395197830e316059e860fcf73815967ee9c1a laundry-3-partial-handled-seed4006.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 cb9c5d10730d601b4b5f6a9bb0771f732b26e80306911643b49a61d6459fb8a3 laundry-3-partial-handled-seed4007.jsonl (episode): grasp +29, observe +60, set apart 1 grasp / 0 observation
  - log sha256 047824e0240c684c21f252a19c1e5ec4ac357276d2b70679b822ddfb18a61b86 laundry-3-partial-handled-seed4008.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 2af60d10857ef6b5562705676565b5846724919a0f7853f47081f3d992ede532 laundry-3-partial-handled-seed4009.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 c566d1c4909511eb10d33de5a38e650c0b7087af79805a0ba7bc439263626b99 laundry-3-partial-handled-seed4010.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 3382736fab9426c2cea9d4e9d2d72fc3ae60f4b526bc19244020f31163462992 laundry-3-partial-handled-seed4011.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 a12e160d2152b1b5bcb1fd97614c552aa6211d3bf878d0ca7f874bf1b7167e3f laundry-3-partial-handled-seed4012.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 e31aeb0a46ab7e063a33ecaf29e3caaa4aa030d6fb923c4712568fb87a22e89a laundry-3-partial-handled-seed4013.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 590eea43fbffecbb8f0b9f4815004465e7de70f7cc529e5cfe395385255995bd laundry-3-partial-handled-seed4014.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 e3bbdd05a8701b1379af4994674097fc4e5ff32b7e661c906c51aa12098d4ce6 laundry-3-partial-handled-seed4015.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 77e9e8b6dad04d44f63f9fa984318a04442bcb3fe89cfbbd3bf902cc8126ec37 laundry-3-partial-handled-seed4016.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 e0872678a8cabe7ca9a3f0389622a106fd05b700a8c02dcc1c0c5e6be4143f89 laundry-3-partial-handled-seed4017.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 4805a01445e39a5e19169c8afc9d31feed8d30f11e2c11ec66630c2c8ce73ab6 laundry-3-partial-handled-seed4018.jsonl (episode): grasp +33, observe +68, set apart 1 grasp / 0 observation
  - log sha256 5a15e8901eebb9213d1c1fc283746e655a5830233d586ff435782c82bfb4c3b3 laundry-3-partial-handled-seed4019.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 b491b83ca3bc6fbd2c34ebffb2ce8ec4def7c59b3fa2be5873e37c326a6abfe6 laundry-3-partial-handled-seed4020.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 7491d53f65a434972aa80c4b7226a0ae326948a226fb3fd1fa9f83a797c72a15 laundry-3-partial-handled-seed4021.jsonl (episode): grasp +10, observe +20, set apart 0 grasp / 0 observation
  - log sha256 bcbc9f0339ddead29447d43d0040e8af508e242a9b7900a24723b651140c853e laundry-3-partial-handled-seed4022.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 e528ad8b1716febc1cc008ee2a453346323cc7ade02973286f0fe7a716850102 laundry-3-partial-handled-seed4023.jsonl (episode): grasp +12, observe +24, set apart 0 grasp / 0 observation
  - log sha256 8c35a9fc782540cf4273a324ac7c08dd1f7f52176eacdb6e7a379b9fb7ebab92 laundry-3-partial-handled-seed4024.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 8dd2aeedba93ab8e115be0cdf60e8c6c37904ca4ea8c282a5fda4dab4fa0fe5b laundry-3-partial-handled-seed4025.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 02c33105393411c66e960d29b4984573610cc5ea32044dcc04d9cca1c75f6922 laundry-3-partial-handled-seed4026.jsonl (episode): grasp +9, observe +22, set apart 2 grasp / 0 observation
  - log sha256 5a341412eef57f70c8dba3b6eba87e252107cc8bab414ddbd4dc613a7e0ef8c6 laundry-3-partial-handled-seed4027.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 9fa905b95085509e1907fec9e894204d080bed6352f961122f3ca9d57122f377 laundry-3-partial-handled-seed4028.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 8c9a6fa463685d6953255dfae208f099a5ecd61cf9be5d794d1f1c9694b075bf laundry-3-partial-handled-seed4029.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 7794191d9b14e9170fe09e115169e3ee87da6becc6f0e43966029e5348e5cf03 laundry-3-partial-handled-seed4030.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 a2a9d0844201be81cb637f69c59920b6e4a1aaf67acc8140093a684f54c4f932 laundry-3-partial-handled-seed4031.jsonl (episode): grasp +26, observe +54, set apart 1 grasp / 0 observation
  - log sha256 1002268d8f48f60beb7ab2e1908c8bee5ded71aac6f2d3dee2cee5dded02fe3e laundry-3-partial-handled-seed4032.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 f9c093e60a9e0cb3fb433ca3d4d7768b3a76478e417e8ffdad6bf098004f5267 laundry-3-partial-handled-seed4033.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 2f655950cb1b27e40e4d8e63d6c4bbc9f7cb9e02a92e345239c7b7982b350d19 laundry-3-partial-handled-seed4034.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 5a93dc88d6da90c118483248b84ec9a2273235116b9e36796bff21f5333274cb laundry-3-partial-handled-seed4035.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 674932bcd44ff43a3503df1c4fb3d767eb7ed7b28dbcebca15dd2530ecc66ddd laundry-3-partial-handled-seed4036.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 891c64c29153cbdf515bcd385b53aeb95dfd816b29c57f4209c28053a250881d laundry-3-partial-handled-seed4037.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 f8f84b5ba87faa197df084f2cf04d23d1d76bde502facdcf0e983c0c4b9489ed laundry-3-partial-handled-seed4038.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 02dbf858b9ef3cbdd0274172a62fd58fe743f5fb5092bd47a9ecd251fff13f13 laundry-3-partial-handled-seed4039.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 fa1ac33186b3e3898827d68954dfe58e9662089c7c67eff945a4b76756ba2d10 laundry-3-partial-handled-seed4040.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 a43d7652a55696ad60778f182f5c5713d690ff8a2cb4c9242dc99d93f442e61f laundry-3-partial-handled-seed4041.jsonl (episode): grasp +26, observe +54, set apart 1 grasp / 0 observation
  - log sha256 2297342108784c84089df2c4bf837d88e0e0289f60cf9b0eadb17a246c85138d laundry-3-partial-handled-seed4042.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 87cb3160ce7ad7b50827f2686e42c19e3663477554b5973d2aa42214d2d570b4 laundry-3-partial-handled-seed4043.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 ddfe1a0b20226afc3bafd2af0bf9093b14030d4dac954dd2217176afa72c8ef2 laundry-3-partial-handled-seed4044.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 f31220e4c82e8c0e292b4dbd1ece31e0cb925baa4f1a9b43b2bc0ae2d8ec07b0 laundry-3-partial-handled-seed4045.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 9047a73b8ebff72a8cee12b0746e00727151220b2fc0957899c4953fc68920f5 laundry-3-partial-handled-seed4046.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 6146d1cf14bbd7a67db5cae94fb4589bc02bc02d54f03052920594e64463571f laundry-3-partial-handled-seed4047.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 99e29bc003ade8d8ea780501a8fc71e49dfdf79142b9aace98f2a91d21ba3836 laundry-3-partial-handled-seed4048.jsonl (episode): grasp +34, observe +70, set apart 1 grasp / 0 observation
  - log sha256 0d50bbcc98f64b6c1e4e4ff89463ad04c3be12491cb62bd4dc897db36e46ef4e laundry-3-partial-handled-seed4049.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 bb3cbcad00cdf3b29803443fdf28b9cff682fa0462fc1ea806e22b9de4bac69a laundry-3-partial-handled-seed4050.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 8526e38f509d8ca143f0622f0fb0e7ff6f59acf8122a0ce400d50c61f1057ae5 laundry-3-partial-handled-seed4051.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 f947390d885243dfbaaf9c39fcc5dcf84aa8f331b50c6952282584f19d1e0552 laundry-3-partial-handled-seed4052.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 e7edf7d8b6018a2bd2c6328ab9113d3ed5c8c6dad07f3a6d14843c38f00668a0 laundry-3-partial-handled-seed4053.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 d61d4686018239f3881a694e6689754b00f7f29ffd006c75030b7e87aa170b24 laundry-3-partial-handled-seed4054.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 9dd62ed15c38b917b9ce7cac5c09b13b602234867700f2b0884ce673fe99bb52 laundry-3-partial-handled-seed4055.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 8cf09ce309f16a3ab26746d246df513f0d4dc658fe35bc1c9d026e951f904b67 laundry-3-partial-handled-seed4056.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 67e66ec7098e1cba6b3ab5e10f0c31d875f02b41a2cdfcf895efe8c2249a5e98 laundry-3-partial-handled-seed4057.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 5cc341d151b57e5b64742fa71da3a9c837dd15459a17280f7545332a349f47b1 laundry-3-partial-handled-seed4058.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 625f5d0f33c2df04f32b25a680eb2152abdabccee267bb7a74d1be5a01c58f0d laundry-3-partial-handled-seed4059.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 145a1ba399062cb42e2a5b1fd596da4cfb773327e6892ac539dcf519e0f17925 laundry-3-partial-handled-seed4060.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 8d1cb426d229fb26f7de8a2c5ce434befe11d6a38a13c32a46cfafe758a8f217 laundry-3-partial-handled-seed4061.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 7f2dc2cb598587ca32ae0d5f680a8562376763b4c664e173d467980db1adc031 laundry-3-partial-handled-seed4062.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 f22870613d13713c3991fe2f8de7d4804799393f4f7e8d5a2c497aa290385f4f laundry-3-partial-handled-seed4063.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 b2479808704dcdb3ebc70ff1692a747bdec2c02968e3b4630ae37088faa643de laundry-3-partial-handled-seed4064.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 8733ee9b8a0fd18d9c5fdd29ca8a9ed4b3c9af12b76033447343328d42dcc6d0 laundry-3-partial-handled-seed4065.jsonl (episode): grasp +18, observe +36, set apart 0 grasp / 0 observation
  - log sha256 1e7f525f55fe58b5f345fab92991e209ab6339454e3d10f3de930cef20e06ab6 laundry-3-partial-handled-seed4066.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 c9baa00886b9abbacb696da27457d552371bcf2ab7b0eef7908a53006b73d93f laundry-3-partial-handled-seed4067.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 b55c75b7275858f79aadb3eda2a5864680799d283a87e4e299d01e7622c0c73f laundry-3-partial-handled-seed4068.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 29ede57344d0a795fe5cb9bc555129e4e4bc8d0624724773cf6cdcb63dfadad4 laundry-3-partial-handled-seed4069.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 da514ec9a637d4ecb598718b18c4ed059ce7c2b7c4b9669de59d319bc601bb3c laundry-3-partial-handled-seed4070.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 abdd0649f426a151e4f95af7cc90470acb7ec0fdafed12d651d3e5007789d8cf laundry-3-partial-handled-seed4071.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 56cd7b054862a767f2edca4fbfdc39b35dfa6917b98004f8b18d5c95754ef975 laundry-3-partial-handled-seed4072.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 00fe32178eadc54a52bad95ba419ed6aa216eab1ad5dec463a28f2d22c3ee903 laundry-3-partial-handled-seed4073.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 d24dbc13722994ea69b0b2c4cf4d56a1af48efc0c337a389b88b7e17e83cd4c9 laundry-3-partial-handled-seed4074.jsonl (episode): grasp +27, observe +56, set apart 1 grasp / 0 observation
  - log sha256 7e7789bdf670d2e04dda117095c39ed4248735e4d02f6176b368b23a5583ce25 laundry-3-partial-handled-seed4075.jsonl (episode): grasp +33, observe +66, set apart 0 grasp / 0 observation
  - log sha256 6f1beb700a5abc89e2cc379728e0e8444bbfd71c5514d2955175cd48bed60843 laundry-3-partial-handled-seed4076.jsonl (episode): grasp +33, observe +68, set apart 1 grasp / 0 observation
  - log sha256 74fae48dc4a29857888be2f8d4163352c2a4ef0ef8da9be50cbbb8edcccd725a laundry-3-partial-handled-seed4077.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 517b0e85096df3d51e26209df08903a032dcd05a6f6e711f0754dbc79efb17f4 laundry-3-partial-handled-seed4078.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 6010b43a50e7bfaa01cfb4e46a92aba35e128a27f4791d5d39f3cf00e9faac50 laundry-3-partial-handled-seed4079.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 d0cb388fdd527581115068d1f710084193278cc7f4c24ed1446b1727a9e2f454 laundry-3-partial-handled-seed4080.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 b2c44cd2403501c7dd79bb16cb57d3055d9c6774b615974ed12266a17beb4bbf laundry-3-partial-handled-seed4081.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 187175859f876c698e343405930fe7d1f60dc7f187cdcdb2afb1630dd33dac6f laundry-3-partial-handled-seed4082.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 41c394b2e693ffcedc2470b239f93a815d3228e461ae3ede00b7557776ba9df0 laundry-3-partial-handled-seed4083.jsonl (episode): grasp +8, observe +20, set apart 2 grasp / 0 observation
  - log sha256 932b2bfe7ee9799521063b057f97828d16d54b92cc1dfb3c414661ccb74f9ec2 laundry-3-partial-handled-seed4084.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 1db264620ddbdc24fa7cfa614c8be698f48f8272dfd52e2f410830d1d9a40e82 laundry-3-partial-handled-seed4085.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 0571d3c86714401e282f30bdd7ba9d15812276a066e1c9f128ebe17baafd57c8 laundry-3-partial-handled-seed4086.jsonl (episode): grasp +31, observe +66, set apart 2 grasp / 0 observation
  - log sha256 56b5b9e4028c308cdc205ff97f4a61f091c4764678369941801ff1fd1c8321fc laundry-3-partial-handled-seed4087.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 e4d2905695c4c505bf02c0e597aa065f7a171912145f1faa906334728b417411 laundry-3-partial-handled-seed4088.jsonl (episode): grasp +33, observe +68, set apart 1 grasp / 0 observation
  - log sha256 1a97a03df2e5b5b06fba6f96b773b73ac6d7972886d3df2170fa65acc12d9f66 laundry-3-partial-handled-seed4089.jsonl (episode): grasp +29, observe +60, set apart 1 grasp / 0 observation
  - log sha256 bfe3adcf7ef6f155b952c29b0915c2224624d034074e9c9f8ca4b1c86c8947eb laundry-3-partial-handled-seed4090.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 003c5f79d799b693d884a36d03c826c8aae05bc5bed19a6697f0dedb9718cb8b laundry-3-partial-handled-seed4091.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 fa8533d3a22840d2b91b07b9149cc1e945acac407e8895632b12cc13588f777a laundry-3-partial-handled-seed4092.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 e69300c74e4ee6aa32524facc3d7ae7fffdb764adf925bef7e42693030016c4c laundry-3-partial-handled-seed4093.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 45ba6031551b4b6f62316105235a87c0b893cb540afa396c9591a3dd049b8f31 laundry-3-partial-handled-seed4094.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 987fe66d6a9b6c2a759d438943949039751a392038894cdd3f23909d1a2ae23f laundry-3-partial-handled-seed4095.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 29b570c5c7eaffa7b4310b5a54f88c4aa4cb8896825a80d8abec205c0f6db527 laundry-3-partial-handled-seed4096.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 23131b1195c9321861ffac50bb4e2c23224cedfd1af8fa45361ce7490c487eb4 laundry-3-partial-handled-seed4097.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 072189ad598da8b9a36407de7572d35843ebcc1419ebb09170565b234d7e1279 laundry-3-partial-handled-seed4098.jsonl (episode): grasp +24, observe +50, set apart 1 grasp / 0 observation
  - log sha256 d3d196471aae0d77d0bb243320b5f75ca1b51b7e863fcb371882ea8e9bfaed87 laundry-3-partial-handled-seed4099.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 cb450f04228b0db827a30246fd930408d2a2ce6485087d3b367bd85a7d1360cb laundry-3-partial-handled-seed4100.jsonl (episode): grasp +28, observe +58, set apart 1 grasp / 0 observation
  - log sha256 f82ef1a61c8d120c56325d18bbea9c4ae85d78b1eee000e4e165129d0e362e3c laundry-3-partial-seed4001.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 0ddfc0774c9981355d8049d821dd24f7219ae4f9fe1301968a115c2318bdcde0 laundry-3-partial-seed4002.jsonl (episode): grasp +4, observe +8, set apart 3 grasp / 6 observation
  - log sha256 87d959fe68e5780e49f11b5d5d9e53e7ca5ae15820afbcac1c9be2aa3a069e57 laundry-3-partial-seed4003.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 dfd70a903ea83f8df785b678f816e0566892e58033633131ff51cd1a5f08e7d3 laundry-3-partial-seed4004.jsonl (episode): grasp +24, observe +50, set apart 1 grasp / 0 observation
  - log sha256 468d1652371330029aaa2f308aafd89e8e11d88667124b32d09366ac4cfffd74 laundry-3-partial-seed4005.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 c2469b0157035a48758c1f884f8c056a6a3a4a910c4caaecae1fc816311cfe2a laundry-3-partial-seed4006.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 114a3ba361b455ae2905eabbe4875da87975273d6214154383a940721976bb3b laundry-3-partial-seed4007.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 bdf1dda1e7b13062667fda104915a5a409db75dc9e1c3ad067464fb7749c0e6f laundry-3-partial-seed4008.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 f764771ff643231fe77858eba92a5e6d5b4c606fb7079d1ae4b9382ae5341353 laundry-3-partial-seed4009.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 ba6436bbef2e7269d7b0f6d06869dede118a4f166a28471a14039a3e8d258b8d laundry-3-partial-seed4010.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 3c7c1cc1be933e643aa822c3153f9499515a89cbadf70dfb6a2ce5e76597cef0 laundry-3-partial-seed4011.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 3fa79218b927e132dae10f773c406e585efec103393274a9b37e510e866b798c laundry-3-partial-seed4012.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 a24a33060120e5d0d35711cb1a62fa273bc0c65075fa27024f60e4b7f046759b laundry-3-partial-seed4013.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 7eeca3a4045ada34666f75f8ad93011fd0eeac8e8f75e6bba9568acfe877b837 laundry-3-partial-seed4014.jsonl (episode): grasp +18, observe +40, set apart 2 grasp / 0 observation
  - log sha256 1e251c3724c78d3ac9f03ce55b6f201cd03235f4b16cfc8925e4f7fab0a39a15 laundry-3-partial-seed4015.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 d7747abccf88e8069e58eae884294a714c245e2b3908542c0707241aa7d2dc65 laundry-3-partial-seed4016.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 f198381a9939b4c4afea50103856046bf3de42b917c2d755d88d29bb13e2372d laundry-3-partial-seed4017.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 dc886399b9471c711385c2b2f42412616f91c1cbc57954e92d3741b13a9a893e laundry-3-partial-seed4018.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 876fed0319a76dd159489c036d0e8bb6d305398cc337ab3324cc75f527a50eee laundry-3-partial-seed4019.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 158e0b213cbc320756e4a4043153889872f3dddd09ff832407381c85cd5d4daa laundry-3-partial-seed4020.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 a8a72bb2dea722c8dad429142cc7f67b1b61eed74487daee818af78cd294bf60 laundry-3-partial-seed4021.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 88c3755c81e2e01bf857c6c119e7f7e199b7d79055191f12dfa72e9443c23422 laundry-3-partial-seed4022.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 e90aedef123d67ab9101b0da83b4aaa7c6b55b0472c6841fefdc778df0025946 laundry-3-partial-seed4023.jsonl (episode): grasp +20, observe +42, set apart 1 grasp / 0 observation
  - log sha256 f120a1e1438ab4fcf7598b99200429b726f6d13f5f622ff25763fe9c0740bb56 laundry-3-partial-seed4024.jsonl (episode): grasp +35, observe +72, set apart 1 grasp / 0 observation
  - log sha256 769c96eb5805eaf552e9e5d28ce225d1f4f0d7be32808da1d337c41b4c4a6e49 laundry-3-partial-seed4025.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 2b2421fb4c4d3e9d80ed505c8f97b3facb1ba0408d93341b2bb41cd4c693b787 laundry-3-partial-seed4026.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 01f9971b8ba9fda846b2779afe6e13ef65a8bac4c952624bee95027d9c31e479 laundry-3-partial-seed4027.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 af0be551c1d6921e7484f60be744bbce330084282df7140053a537132372edc0 laundry-3-partial-seed4028.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 bfeac628d46db3d094028b29912590bd748a73d1c7f7a65d4db8c7c28b64fc08 laundry-3-partial-seed4029.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 de602946d2c7697a49fae2ff582b013ec12d6597fd1b361c2e9799661db42f93 laundry-3-partial-seed4030.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 b2d33167ae9487333f42ecf823080f0961ebf4844e5ee8ee3893487c68b0d862 laundry-3-partial-seed4031.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 e5bc462eb2b4cf1e1c2444a5e3300e0f6a028b70b50f6aa94a14535419321547 laundry-3-partial-seed4032.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 3cd8b958212efe251044b743ce7a71fff626a1192a54348ed73a8cd7bac8b207 laundry-3-partial-seed4033.jsonl (episode): grasp +23, observe +48, set apart 1 grasp / 0 observation
  - log sha256 34ca1555044ec6fbfba67819430595908ffe68a09c29a6723143248dacf84a4b laundry-3-partial-seed4034.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 a69bbdf5f68f8e14125b8d820b856f259b495fa1696aa7c58ac871e4ef973681 laundry-3-partial-seed4035.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 a1337edef5027329a3575047232ee2e4eaad5071bace81db6a8123dd9d816895 laundry-3-partial-seed4036.jsonl (episode): grasp +32, observe +66, set apart 1 grasp / 0 observation
  - log sha256 41998fa9498e6fd998ca4c0a0187576b2ff0332c1a4233db570679d2595948b5 laundry-3-partial-seed4037.jsonl (episode): grasp +20, observe +42, set apart 1 grasp / 0 observation
  - log sha256 280cc123e34694320422f1adf65714f20134b1095691700ca9405dad0eab01d9 laundry-3-partial-seed4038.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 af72c7f8336a36c32aba6f7d5a0d46b58c4df45f024fd1f89dd94f923e6e3bc2 laundry-3-partial-seed4039.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 56a266347050a868e253e5e37070e046f6b924146eb4b4425c96bb164ab9936c laundry-3-partial-seed4040.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 bd257a9b427e8680004628171ece177ead705037eba6084db548fc6f706df788 laundry-3-partial-seed4041.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 5e4cea88aa498550383899882840664f9e92c8c57ae1c0961a06b945e88f9ad3 laundry-3-partial-seed4042.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 81c185d0872267aea595172000c1cd683d6e7fb540f7610d8713eab2e9e87272 laundry-3-partial-seed4043.jsonl (episode): grasp +36, observe +74, set apart 1 grasp / 0 observation
  - log sha256 ff298fd08cd4f5da43abbc91f9f1be8a34c157c5dc4f8c305134cff05a0eae59 laundry-3-partial-seed4044.jsonl (episode): grasp +33, observe +68, set apart 1 grasp / 0 observation
  - log sha256 b02807eb27b732f87235afc41a0d94cf21a023fd22b142f25e8927a4d4a9e40e laundry-3-partial-seed4045.jsonl (episode): grasp +36, observe +74, set apart 1 grasp / 0 observation
  - log sha256 1a7d40fe597d5b4258acbfabf1923f8dd10f13174213bccddda20c420d8907fb laundry-3-partial-seed4046.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 5e51448415d542df4c3482b54bd88d7fa66257206734231164b1eff984097e06 laundry-3-partial-seed4047.jsonl (episode): grasp +38, observe +78, set apart 1 grasp / 0 observation
  - log sha256 425483d27347f013eb71d40ffb86bb7190dc6020105011eae7bc7823568d0b1a laundry-3-partial-seed4048.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 e9205bbc802987287ff9103b10968aa921f0153bc89e2a32ae66a47fb05565f7 laundry-3-partial-seed4049.jsonl (episode): grasp +39, observe +80, set apart 1 grasp / 0 observation
  - log sha256 e4ef2b8acc78abc32b1420268c4059ba42442b37c288ea2a8543770dec54dfc3 laundry-3-partial-seed4050.jsonl (episode): grasp +35, observe +72, set apart 1 grasp / 0 observation
  - log sha256 2e4a2eee03f5705f606eb5204bb5912d41f23b6907a1931741710f2e7dacdc0e laundry-3-partial-seed4051.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 5b9150bf420c42da45c3816c058600bafd9ed096cdd1a641da4541bf47d0d3f6 laundry-3-partial-seed4052.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 4ffd31e4f8cc9f3957ec70cf3561925bfd36aafd6404aa3eb85199aa19a47bab laundry-3-partial-seed4053.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 3443c8ed6461ef4ee49aff06496f46a4264bcdd69695a8e9dbf571fb30e0237c laundry-3-partial-seed4054.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 144bee46ca9b6317bb5f88eff8c8a8df4c6f89c030cc2d83b9c114e54eae0bc7 laundry-3-partial-seed4055.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 eb54ef347625353021b2b07129dca3394e6c4068d50de0ac417a60c1896e50a4 laundry-3-partial-seed4056.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 2957840d68fb524bed996b23a28d233b7de954b20b0a3d9c6c85e6ff990a99c5 laundry-3-partial-seed4057.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 646a2dc2bbcd119a6dcfc9ae61992faee53a3c255f9049b0830af6c5dd53535e laundry-3-partial-seed4058.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 3aea90e528528bb250ebd7e2570dda24ae06ac6a4aa79fba8eca041689099019 laundry-3-partial-seed4059.jsonl (episode): grasp +15, observe +34, set apart 2 grasp / 0 observation
  - log sha256 bd337f35a762c8cdeb3d5220f81cfdc8e3ef4a6560257f0f6255bc2c331374ab laundry-3-partial-seed4060.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 0025901cb62dfb0c590b844c53ac8bced55ef7e40d4e9dd220e00b2d57365475 laundry-3-partial-seed4061.jsonl (episode): grasp +34, observe +70, set apart 1 grasp / 0 observation
  - log sha256 f4605dfccd7f9b149a54d284f5ef32222f0ac5c2fe5d97b011f9f72f34ce3a80 laundry-3-partial-seed4062.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 f7db08d60ca697b8c1e958ca0c78e7cedd99965e775a26f951b38a438ba40f48 laundry-3-partial-seed4063.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 cba726c87642a25d85922fe28fee3ac7b1b4d21d2a38d281194b480e85605f6f laundry-3-partial-seed4064.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 a566d3eee6655c77cda6eba2889422bf224599d3e2855674b9175b436780098c laundry-3-partial-seed4065.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 837a61b5eda2cc87399b0dd0975aeefb69cc110ab5bc54bcd4c6d69ddcc101c5 laundry-3-partial-seed4066.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 9416db0aa8f75013c7f3444d72c8dbd82cb31662dd4248a440b3cb2f1d1175a1 laundry-3-partial-seed4067.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 006c7eccc43c5b9a625d3ca8f9af8783a406873a03666ada7b3f8d42e09d6631 laundry-3-partial-seed4068.jsonl (episode): grasp +27, observe +56, set apart 3 grasp / 4 observation
  - log sha256 c26f7fcbb1b78acfbdbf95ebe0141b5830ef8b4fafa6f27c622c01a190a2c58c laundry-3-partial-seed4069.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 08b1a2246e7b936e25d31c3972f2229baeb54767d0b78fb604d4eea600be5d82 laundry-3-partial-seed4070.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 3f4620a57ea35f1722541f0cf7c709ea08b72847d1ed5f8be1156fd7dcbbf1c9 laundry-3-partial-seed4071.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 a43488960ce8f5c7a7b21c1dc90524530e5763a256ca56d29bb641a5d7f18196 laundry-3-partial-seed4072.jsonl (episode): grasp +15, observe +30, set apart 0 grasp / 0 observation
  - log sha256 9d3c9847c8d18eb8dc289945d3fcc4115690475f50c1e2f81bce3de1e2b2c5e9 laundry-3-partial-seed4073.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 4b23cae77c857c825a325ec6a25440f127afe65bfaf5a2066a99900f9f5be4cf laundry-3-partial-seed4074.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 a5eb64024ebc9e42e71d71ad281cbd37bd80500f6fcda5512df4deccb7e230e5 laundry-3-partial-seed4075.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 e1c3dbeb96b06928c1fef582dcd466bc234f5b9ea13394eed2b256914d4dd741 laundry-3-partial-seed4076.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 9571e8705b8308c711a6ac0250cbc50a2a663ea792a5d6e5b68f01c17fb78554 laundry-3-partial-seed4077.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 4dcedee69e60409fa66c8d6baa2e7a97adbdc35b0b48be8ac19a194777f2ddb4 laundry-3-partial-seed4078.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 87a5fb558c95fd22e13d4135a48a064457232fc6706b44aa3f2ca35d26d5ae13 laundry-3-partial-seed4079.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 33a5273e0a3df92ec6cf3e5cfa2aca933e09ab53482451fea2bbfddfd3b962e6 laundry-3-partial-seed4080.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 11c0e41bbbd333fb057e13e71db09ceed8cde57638f9ce6e5d61aad59ba63f73 laundry-3-partial-seed4081.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 3841fc8b11745ce6a20071cc4c72dbeede3209b38be9daeafb687cac02af0745 laundry-3-partial-seed4082.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 bdfc0787927e9d056588b48e4dbf58e12df498db46f285386c0eafcbb9c5601b laundry-3-partial-seed4083.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 701b70a5cf77f10b523791488f0a73f73bfc5700a68051240fe7d1fdfeec803f laundry-3-partial-seed4084.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 76e846a64ce892e06b230c57eea3303942b8e912693a3964340ccc34f38d8b08 laundry-3-partial-seed4085.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 b8a97eeaeb18078437015045e241dd588f64ac2dc5f2d4ea2feb7d2d77d6018d laundry-3-partial-seed4086.jsonl (episode): grasp +34, observe +70, set apart 1 grasp / 0 observation
  - log sha256 c3d2ec8bb8ffb971a17f22449dccd54febce687cb8a57df4e5976c1d511c30ed laundry-3-partial-seed4087.jsonl (episode): grasp +28, observe +58, set apart 1 grasp / 0 observation
  - log sha256 feb250a9e2b3de54fcfdff4ee4ace758ad092acaf4157b8bd23b72009e105dcb laundry-3-partial-seed4088.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 79acf298e4ab42e383596079ea9a8c432c97e1bf73c54cc83592bc729ee563a3 laundry-3-partial-seed4089.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 32a9cc582b93d5446af6565c33d756486fabeded15aa95377626dfcdeb779673 laundry-3-partial-seed4090.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 c78714bba7d89e8019607deaa12256174d09f16df0ee9a8648abe9c4aedf41d7 laundry-3-partial-seed4091.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 f455b4341595097b9923c2e7b1000d75f919e636acace91f03bcdc3aea030c74 laundry-3-partial-seed4092.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 2d40e736196a97acda854c26599c6a00476238e4458819ffc1e3c29f10f9ed29 laundry-3-partial-seed4093.jsonl (episode): grasp +36, observe +74, set apart 1 grasp / 0 observation
  - log sha256 21fea7d3362177f3aabdd4c55e1654a750f1cb734ba4e6b1129d4e752fd875c9 laundry-3-partial-seed4094.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 89785609cf789c88d6e9b5bae474155044173bcc71def84a43b254c9f6435728 laundry-3-partial-seed4095.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 1263625821ead4b2f4dc313cd7de4e524af768d7c2f4eb4f9b9bd2cdbc0af485 laundry-3-partial-seed4096.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 4b9a03ea4c1c1be7a793ba496f509c0df2636f0765e2540d64ba318cf763da09 laundry-3-partial-seed4097.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 2e41acfc0285c19b1a4db91e970adc7d8fc8d9aed6b265371033a444dbd4a204 laundry-3-partial-seed4098.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 29511f2bf3f7fc1efaa017448a864799106feda46525e2f684053fb8a92997ae laundry-3-partial-seed4099.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 97d47458932132c710ebe86657248cea04c134727d983313c0cf1cf9cfa065ff laundry-3-partial-seed4100.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - added grasp[move L->R highest deep/config-1]: [[0, 0, 0, 0, 0], [0, 1, 0, 0, 0], [0, 4, 16, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R highest shallow/config-1]: [[2, 0, 0, 0, 0], [43, 19, 0, 0, 0], [102, 8, 6, 0, 0], [15, 3, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R highest shallow/config-3]: [[0, 0, 0, 0, 0], [8, 10, 0, 0, 0], [297, 48, 33, 0, 0], [68, 15, 5, 8, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-1]: [[0, 0, 0, 0, 0], [0, 5, 0, 0, 0], [0, 5, 63, 0, 0], [1, 5, 36, 113, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-3]: [[0, 0, 0, 0, 0], [80, 34, 0, 0, 0], [134, 33, 103, 0, 0], [3, 3, 0, 3, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-1]: [[0, 0, 0, 0, 0], [47, 31, 0, 0, 0], [18, 8, 6, 0, 0], [127, 46, 48, 1, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-3]: [[0, 0, 0, 0, 0], [19, 7, 0, 0, 0], [181, 43, 45, 0, 0], [45, 15, 4, 2, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-1]: [[0, 0, 0, 0, 0], [0, 4, 0, 0, 0], [0, 1, 68, 0, 0], [0, 4, 52, 157, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-3]: [[0, 0, 0, 0, 0], [45, 42, 0, 0, 0], [94, 47, 102, 0, 0], [8, 1, 2, 1, 0], [0, 0, 0, 0, 0]]
  - added grasp[remove L]: [[0, 0, 0, 0, 0], [0, 271, 0, 0, 0], [0, 4, 2, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[remove R]: [[0, 0, 0, 0, 0], [2, 275, 0, 0, 0], [0, 7, 5, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added observe[left]: [[1525, 6, 0, 0, 0], [0, 536, 56, 0, 0], [0, 89, 745, 167, 12], [0, 16, 93, 149, 22], [0, 0, 0, 0, 0]]
  - added observe[right]: [[1526, 0, 0, 0, 0], [2, 547, 71, 4, 1], [0, 80, 555, 107, 8], [0, 12, 77, 406, 20], [0, 0, 0, 0, 0]]
discount: 0.95
rewards:
  remove_several: -100.0
  remove_one: 1.0
  remove_last: 5.0
  otherwise: -1.0
initial_belief:
  left: [1.0, 0.0, 0.0, 0.0, 0.0]
  right: [0.0, 0.25, 0.25, 0.25, 0.25]
more_than_three:
  4: 0.5
  5: 0.5
actions: paper
smoothing:
  alpha: 1.0
grasp:
  move R->L highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 1, 13, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 0, 15]
  move R->L highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 1, 15, 0, 0]
    - [0, 1, 0, 13, 0]
    - [0, 0, 0, 0, 15]
  move R->L highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 15, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 0, 15]
  move R->L highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 392
    table:
    - [0, 0, 0, 0, 0]
    - [59, 34, 0, 0, 0]
    - [30, 11, 6, 0, 0]
    - [137, 49, 50, 1, 0]
    - [7, 3, 5, 0, 0]
    notes: clothsep learn added 332 samples (the provenance lists them)
  move R->L highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 420
    table:
    - [0, 0, 0, 0, 0]
    - [28, 13, 0, 0, 0]
    - [192, 46, 45, 0, 0]
    - [57, 17, 5, 2, 0]
    - [9, 3, 3, 0, 0]
    notes: clothsep learn added 361 samples (the provenance lists them)
  move R->L wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 346
    table:
    - [0, 0, 0, 0, 0]
    - [0, 19, 0, 0, 0]
    - [1, 1, 82, 0, 0]
    - [0, 4, 56, 168, 0]
    - [0, 0, 0, 3, 12]
    notes: clothsep learn added 286 samples (the provenance lists them)
  move R->L wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 15, 0, 0]
    - [0, 0, 1, 14, 0]
    - [0, 0, 0, 2, 13]
  move R->L wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 14, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 1, 14]
  move R->L wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [9, 6, 0, 0, 0]
    - [11, 2, 2, 0, 0]
    - [10, 2, 0, 3, 0]
    - [10, 2, 2, 1, 0]
  move R->L wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 402
    table:
    - [0, 0, 0, 0, 0]
    - [53, 49, 0, 0, 0]
    - [106, 50, 102, 0, 0]
    - [18, 3, 4, 2, 0]
    - [9, 1, 1, 1, 3]
    notes: clothsep learn added 342 samples (the provenance lists them)
  move L->R highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 80
    table:
    - [0, 0, 0, 0, 0]
    - [0, 16, 0, 0, 0]
    - [0, 5, 29, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 0, 15]
    notes: clothsep learn added 21 samples (the provenance lists them)
  move L->R highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 1, 15, 0, 0]
    - [0, 1, 0, 13, 0]
    - [0, 0, 0, 0, 15]
  move L->R highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 15, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 0, 15]
  move L->R highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 258
    table:
    - [2, 0, 0, 0, 0]
    - [55, 22, 0, 0, 0]
    - [114, 11, 6, 0, 0]
    - [25, 6, 2, 0, 0]
    - [7, 3, 5, 0, 0]
    notes: clothsep learn added 198 samples (the provenance lists them)
  move L->R highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 551
    table:
    - [0, 0, 0, 0, 0]
    - [17, 16, 0, 0, 0]
    - [308, 51, 33, 0, 0]
    - [80, 17, 6, 8, 0]
    - [9, 3, 3, 0, 0]
    notes: clothsep learn added 492 samples (the provenance lists them)
  move L->R wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 288
    table:
    - [0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0]
    - [1, 5, 77, 0, 0]
    - [1, 5, 40, 124, 0]
    - [0, 0, 0, 3, 12]
    notes: clothsep learn added 228 samples (the provenance lists them)
  move L->R wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 15, 0, 0]
    - [0, 0, 1, 14, 0]
    - [0, 0, 0, 2, 13]
  move L->R wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 14, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 1, 14]
  move L->R wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [9, 6, 0, 0, 0]
    - [11, 2, 2, 0, 0]
    - [10, 2, 0, 3, 0]
    - [10, 2, 2, 1, 0]
  move L->R wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 453
    table:
    - [0, 0, 0, 0, 0]
    - [88, 41, 0, 0, 0]
    - [146, 36, 103, 0, 0]
    - [13, 5, 2, 4, 0]
    - [9, 1, 1, 1, 3]
    notes: clothsep learn added 393 samples (the provenance lists them)
  remove L:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 337
    table:
    - [0, 0, 0, 0, 0]
    - [0, 286, 0, 0, 0]
    - [0, 18, 3, 0, 0]
    - [0, 12, 2, 1, 0]
    - [0, 4, 10, 0, 1]
    notes: clothsep learn added 277 samples (the provenance lists them)
  remove R:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 349
    table:
    - [0, 0, 0, 0, 0]
    - [2, 290, 0, 0, 0]
    - [0, 21, 6, 0, 0]
    - [0, 12, 2, 1, 0]
    - [0, 4, 10, 0, 1]
    notes: clothsep learn added 289 samples (the provenance lists them)
observe:
  left:
    units: counts
    source: 'twin calibration: one sample per area and trial (garments there against seen there)'
    trials: 5132
    table:
    - [2382, 7, 0, 0, 0]
    - [0, 865, 57, 0, 0]
    - [0, 101, 906, 171, 12]
    - [0, 18, 119, 293, 25]
    - [0, 0, 8, 35, 133]
    notes: clothsep learn added 3416 samples (the provenance lists them)
  right:
    units: counts
    source: 'twin calibration: one sample per area and trial (garments there against seen there)'
    trials: 5132
    table:
    - [2383, 1, 0, 0, 0]
    - [2, 876, 72, 4, 1]
    - [0, 92, 716, 111, 8]
    - [0, 14, 103, 550, 23]
    - [0, 0, 8, 35, 133]
    notes: clothsep learn added 3416 samples (the provenance lists them)
